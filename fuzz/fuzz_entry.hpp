#pragma once
// The fuzzing entry points, shared by the libFuzzer targets (fuzz_config.cpp,
// fuzz_voltage_csv.cpp, built with clang) and by the GoogleTest replay of the
// committed corpus and regressions (tests/io/fuzz_regression_test.cpp, built
// with the project's compiler), so `make test` exercises every input the fuzzers
// were ever seeded with or crashed on.
//
// An expected rejection returns normally: the library's ConfigError /
// InputError (whose message must start with the source name) or any other
// std::exception (e.g. the std::runtime_error of replay_open_loop). Anything
// else is a bug and ends in fuzz_failure(), which prints what broke and
// aborts: a non-std exception, a broken invariant, or (caught by the fuzzer or
// the sanitizers) a crash, a sanitizer report, a hang.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <string_view>

#include <algorithm>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/log_table.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/io/voltage_csv.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/rig/datagram.hpp"
#include "ehagp/rig/protection.hpp"
#include "ehagp/sim/open_loop.hpp"
#include "ehagp/sweep/run_plan.hpp"
#include "ehagp/sweep/sweep_spec.hpp"

namespace ehagp::fuzz {

[[noreturn]] inline void fuzz_failure(const std::string& what) {
  std::fprintf(stderr, "ehagp fuzz: BUG: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An error message must say where: it starts with the source name.
inline void check_names_source(const std::exception& e, const std::string& source) {
  const std::string_view msg = e.what();
  if (msg.substr(0, source.size()) != source) {
    fuzz_failure("error message does not start with the source name \"" + source + "\": " + std::string(msg));
  }
}

// Bytes as a TOML scenario file applied onto the default Scenario. An accepted
// document must also round-trip: its dump loads back and dumps the same text.
inline void fuzz_config(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.toml";
  Scenario scenario;
  try {
    apply_toml(scenario, text, source);
  } catch (const ConfigError& e) {
    check_names_source(e, source);
    return;
  } catch (const std::exception&) {
    return;  // any other standard exception is a clean rejection too
  } catch (...) {
    fuzz_failure("apply_toml threw something that is not a std::exception");
  }
  const std::string dumped = dump_scenario_toml(scenario);
  Scenario again;
  try {
    apply_toml(again, dumped, "dump.toml");
  } catch (const std::exception& e) {
    fuzz_failure(std::string("an accepted scenario does not load back from its dump: ") + e.what() +
                 "\n--- dump ---\n" + dumped);
  }
  if (dump_scenario_toml(again) != dumped) {
    fuzz_failure("an accepted scenario does not dump the same text after loading its dump\n--- dump ---\n" + dumped);
  }
}

// At most kMaxReplayRows samples spanning at most kMaxReplaySpanS seconds of a
// source, so the open-loop replay of a fuzzed input stays short (<= about 500 plant steps).
class BoundedVoltageSource final : public VoltageSource {
 public:
  static constexpr std::size_t kMaxReplayRows = 64;
  static constexpr double kMaxReplaySpanS = 0.5;

  explicit BoundedVoltageSource(VoltageSource& inner) : inner_(inner) {}
  bool next(VoltageSample& out) override {
    if (rows_ == kMaxReplayRows || !inner_.next(out)) return false;
    if (rows_ == 0) first_t_ = out.t;
    if (out.t - first_t_ > kMaxReplaySpanS) return false;
    ++rows_;
    return true;
  }

 private:
  VoltageSource& inner_;
  std::size_t rows_ = 0;
  double first_t_ = 0.0;
};

// Bytes as a voltage CSV stream: drained once (every sample finite, time
// strictly increasing, the line count right), then the first rows replayed
// open loop through the default plant.
inline void fuzz_voltage_csv(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.csv";
  std::uint64_t samples = 0;
  try {
    std::istringstream in(text);
    CsvVoltageSource csv(in, source);
    VoltageSample v;
    double previous_t = 0.0;
    while (csv.next(v)) {
      if (!std::isfinite(v.t) || !std::isfinite(v.u)) fuzz_failure("a non-finite sample was accepted");
      if (samples > 0 && !(v.t > previous_t)) fuzz_failure("a non-increasing time was accepted");
      previous_t = v.t;
      ++samples;
      if (csv.line() < samples + 1) fuzz_failure("line() counts fewer lines than header + samples");
    }
  } catch (const InputError& e) {
    check_names_source(e, source);
    return;
  } catch (const std::exception&) {
    return;
  } catch (...) {
    fuzz_failure("CsvVoltageSource threw something that is not a std::exception");
  }

  // Accepted: replay the first rows open loop through the default (paper) plant.
  static const Scenario scenario;
  static const EhaPlant plant(scenario.plant);
  try {
    std::istringstream in(text);
    CsvVoltageSource csv(in, source);
    BoundedVoltageSource bounded(csv);
    std::uint64_t rows = 0;
    const OpenLoopSummary summary = replay_open_loop(plant, scenario.simulation, bounded, [&](const OpenLoopRow& r) {
      if (++rows > 100000) fuzz_failure("replay of at most 0.5 s emits more than 100000 rows");
      if (!std::isfinite(r.t)) fuzz_failure("replay emitted a non-finite time");
    });
    if (summary.rows != rows) fuzz_failure("replay summary.rows differs from the rows emitted");
  } catch (const std::exception&) {
    return;  // replay_open_loop rejects e.g. an input without data rows
  }
}

// Bytes as a sweep spec (issue 16). An accepted spec must plan exactly
// run_count() runs with distinct ids, shards that partition the plan, and one
// fingerprint; specs of more than 2000 runs are only parsed (planning is O(runs)).
inline void fuzz_sweep_spec(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.toml";
  SweepSpec spec;
  try {
    spec = parse_sweep_spec(text, source, "/nonexistent-ehagp-fuzz-dir");
  } catch (const ConfigError& e) {
    check_names_source(e, source);
    return;
  } catch (const std::exception&) {
    return;
  } catch (...) {
    fuzz_failure("parse_sweep_spec threw something that is not a std::exception");
  }
  if (spec.run_count() == 0 || spec.run_count() > 2000) return;
  const std::vector<PlannedRun> plan = plan_runs(spec);
  if (plan.size() != spec.run_count()) fuzz_failure("plan_runs does not plan run_count() runs");
  std::set<std::string> ids;
  for (const PlannedRun& r : plan) {
    if (!ids.insert(r.id).second) fuzz_failure("two planned runs share the id " + r.id);
  }
  const std::size_t half = plan_runs(spec, Shard{1, 2}).size() + plan_runs(spec, Shard{2, 2}).size();
  if (half != plan.size()) fuzz_failure("shards 1/2 and 2/2 do not add up to the plan");
  if (plan_fingerprint(spec) != plan_fingerprint(spec)) fuzz_failure("the plan fingerprint is not deterministic");
}

// Bytes as a run log read by fit-gp (issue 16): LogTable::read with the
// columns of the default features, then the GP pairs. Every accepted pair is
// finite and there are fewer pairs than rows.
inline void fuzz_run_log(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.csv";
  const std::vector<GpFeature> features{GpFeature::kS, GpFeature::kXdot, GpFeature::kUPrev};
  try {
    std::istringstream in(text);
    const LogTable table = LogTable::read(in, source, log_columns_for_pairs(features), 5000);
    const LoggedGpPairs pairs = logged_gp_pairs(table, features, source);
    if (static_cast<std::size_t>(pairs.labels.size()) >= table.rows()) fuzz_failure("more pairs than rows - 1");
    if (!pairs.features.allFinite() || !pairs.labels.allFinite()) fuzz_failure("a non-finite pair was accepted");
  } catch (const InputError& e) {
    check_names_source(e, source);
  } catch (const std::exception&) {
    return;
  } catch (...) {
    fuzz_failure("the run-log reader threw something that is not a std::exception");
  }
}

// Bytes as rig datagrams (issue 24): the whole input decoded as one datagram,
// then cut into 40-byte datagrams fed, in order, to both ends' parsers and the
// hardware protection. An accepted datagram encodes back to the same bytes,
// has a known type and a finite time (and a finite value in a hello or a
// stop); a malformed one names its reason. Whatever arrives, the voltage the
// protection lets out is finite, within u_max_V, and 0 V once it tripped.
inline void fuzz_datagram(const std::uint8_t* data, std::size_t size) {
  using namespace ehagp::rig;
  const auto* bytes = reinterpret_cast<const std::byte*>(data);
  const auto check = [](std::span<const std::byte> b) -> std::optional<Datagram> {
    const Decoded r = decode(b);
    if (!r.datagram) {
      if (std::string_view(decode_error_name(r.error)).size() < 10) fuzz_failure("a decode error without a message");
      if (b.size() != kDatagramSize && r.error != DecodeError::kSize) fuzz_failure("a wrong size not named as one");
      return std::nullopt;
    }
    const Datagram& d = *r.datagram;
    if (b.size() != kDatagramSize) fuzz_failure("a datagram of the wrong size was accepted");
    const DatagramBytes again = encode(d);
    if (!std::equal(again.begin(), again.end(), b.begin())) fuzz_failure("decode then encode changed the bytes");
    if (!std::isfinite(d.time_s)) fuzz_failure("a non-finite time was accepted");
    const bool carries_value = d.type == DatagramType::kMeasurement || d.type == DatagramType::kCommand;
    if (!carries_value && !std::isfinite(d.value)) fuzz_failure("a hello or stop with a non-finite value");
    return d;
  };
  check(std::span<const std::byte>(bytes, size));
  Protection protection(ProtectionParams{}, 0.01);
  const SessionBinding session{sockaddr_in{}, 1};
  for (std::size_t at = 0; at + kDatagramSize <= size; at += kDatagramSize) {
    const std::optional<Datagram> d = check(std::span<const std::byte>(bytes + at, kDatagramSize));
    if (!d) continue;
    if (session.accepts(sockaddr_in{}, *d) != (d->session == 1)) fuzz_failure("the session binding is wrong");
    if (d->type == DatagramType::kMeasurement) protection.check_measurement(d->time_s, d->value);
    if (d->type != DatagramType::kCommand) continue;
    const bool was_tripped = protection.tripped();
    const double u = protection.limit_command(d->value);
    if (!std::isfinite(u) || std::abs(u) > protection.params().u_max_V) fuzz_failure("the protection let out a bad u");
    if (was_tripped && u != 0.0) fuzz_failure("a tripped protection let out a non-zero u");
  }
}

}  // namespace ehagp::fuzz
