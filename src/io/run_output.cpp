#include "ehagp/io/run_output.hpp"

#include <cmath>
#include <stdexcept>

#include "ehagp/io/atomic_file.hpp"
#include "ehagp/common/number_format.hpp"

namespace ehagp {

const std::string& log_csv_header() {
  static const std::string header =
      "t,x,xdot,xddot,x_hat,xdot_hat,xddot_hat,xd,xd_dot,xd_ddot,xd_dddot,e,s,u,d_hat,sigma_d,d_true,label,"
      "kappa,phi,flags";
  return header;
}

LogCsvWriter::LogCsvWriter(const std::string& path) : file_(path) {
  file_.stream() << log_csv_header() << '\n';
}

std::array<double, kLogValueColumns> log_row_values(const TickRecord& r) noexcept {
  const ControlOutput& c = r.control;
  return {r.t,          r.x[0],           r.x[1],          r.x[2],     c.x_hat[0],
          c.x_hat[1],   c.x_hat[2],       c.ref.position,  c.ref.velocity,
          c.ref.acceleration, c.ref.jerk, r.x[0] - c.ref.position, c.s, c.u,
          c.d_hat,      c.sigma_d,        r.d_true,        c.label,    c.kappa,
          c.phi};
}

void LogCsvWriter::on_tick(const TickRecord& r) {
  line_.clear();
  for (const double v : log_row_values(r)) {
    // The label of the first tick does not exist yet: an empty cell, not "nan".
    if (std::isfinite(v)) line_ += shortest_double(v);
    line_ += ',';
  }
  line_ += std::to_string(r.flags);
  line_ += '\n';
  std::ostream& os = file_.stream();
  os << line_;
  if (!os) throw std::runtime_error(file_.path() + ": writing the log failed (disk full?)");
}

void LogCsvWriter::commit() { file_.commit(); }

void write_log_csv(const std::string& path, const RunRecord& record) {
  LogCsvWriter log(path);
  for (const TickRecord& r : record.ticks) log.on_tick(r);
  log.commit();
}

void write_metrics_json(const std::string& path, const Metrics& metrics) {
  write_file_atomically(path, metrics_json(metrics));
}

}  // namespace ehagp
