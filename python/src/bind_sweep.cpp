// Sweeps: on this machine's threads (run_sweep), or batch by batch from Python (a
// Dask task per batch) with the same plan, the same rows and the same files.

#include <pybind11/stl.h>

#include <filesystem>

#include "bindings.hpp"
#include "packed_rows.hpp"
#include "ehagp/sweep/progress.hpp"
#include "ehagp/sweep/sweep_journal.hpp"
#include "ehagp/sweep/sweep_runner.hpp"

namespace ehagp::python {
namespace {

// A parsed spec and the runs of one shard, rebuilt identically from the same text on any worker.
class SweepPlan {
 public:
  SweepPlan(const std::string& text, const std::string& source, const std::string& base_dir,
            const std::vector<std::string>& sets, const std::string& shard)
      : spec_(parse_sweep_spec(text, source, base_dir, sets)), shard_(parse_shard(shard)), plan_(plan_runs(spec_, shard_)) {}
  const SweepSpec& spec() const noexcept { return spec_; }
  const Shard& shard() const noexcept { return shard_; }
  const std::vector<PlannedRun>& runs() const noexcept { return plan_; }

 private:
  SweepSpec spec_;
  Shard shard_;
  std::vector<PlannedRun> plan_;
};

py::dict report_dict(const RunsTable& table, const SweepSummary& summary) {
  py::dict d;
  d["header"] = table.header;
  d["rows"] = table.rows;
  d["summary_json"] = summary_json(summary);
  d["summary_markdown"] = summary_markdown(summary);
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepPlan>(m, "SweepPlan")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::vector<std::string>&,
                    const std::string&>(),
           py::arg("text"), py::arg("source"), py::arg("base_dir"), py::arg("sets"), py::arg("shard"))
      .def_property_readonly("name", [](const SweepPlan& p) { return p.spec().name; })
      .def_property_readonly("size", [](const SweepPlan& p) { return p.runs().size(); })
      .def_property_readonly("header", [](const SweepPlan& p) { return runs_header(p.spec()); })
      .def("run_id", [](const SweepPlan& p, std::size_t k) { return p.runs().at(k).id; }, py::arg("position"))
      .def("run_batch",
           [](const SweepPlan& p, const std::vector<std::size_t>& positions, const std::string& keep_logs_dir) {
             for (const std::size_t k : positions) static_cast<void>(p.runs().at(k));  // IndexError before any run
             // The whole batch on one worker thread: one handoff per batch, not per run (a Dask task runs
             // hundreds of 1 ms runs; a thread start and join per run was most of its overhead).
             const std::string packed = call_interruptible([&](const std::atomic<bool>* stop) {
               std::string out;
               for (const std::size_t k : positions) {
                 const std::vector<std::string> row = run_planned(p.spec(), p.runs()[k], keep_logs_dir, stop);
                 if (row.empty()) break;  // interrupted: the runs before it are kept
                 append_row(out, row);
               }
               return out;
             });
             return py::bytes(packed);
           },
           py::arg("positions"), py::arg("keep_logs_dir") = "",
           "The runs.csv rows of the runs at `positions` of this shard's plan, in that order, packed in one bytes "
           "object (python/src/packed_rows.hpp; SweepJournal.record_batch records them); on an interruption the "
           "rows of the runs finished before it.");

  py::class_<SweepJournal>(m, "SweepJournal")
      .def(py::init([](const SweepPlan& p, const std::string& out_dir) {
             return std::make_unique<SweepJournal>(p.spec(), p.shard(), p.runs(), out_dir);
           }),
           py::arg("plan"), py::arg("out_dir"))
      .def_property_readonly("pending",
                             [](const SweepJournal& j) {
                               std::vector<std::size_t> positions;
                               for (const PlannedRun* r : j.pending()) {
                                 positions.push_back(static_cast<std::size_t>(r - j.plan().data()));
                               }
                               return positions;
                             })
      .def_property_readonly("resumed", &SweepJournal::resumed)
      .def_property_readonly("dropped_torn_line", &SweepJournal::dropped_torn_line)
      .def(
          "record_batch",
          [](SweepJournal& j, const py::bytes& packed) {
            const std::vector<std::vector<std::string>> rows = unpack_rows(std::string_view(packed));
            for (const std::vector<std::string>& row : rows) j.record(row);
            return rows.size();
          },
          py::arg("packed"), "Records each row of SweepPlan.run_batch's bytes, in order; returns how many.")
      .def("finish", [](SweepJournal& j) {
        const RunsTable& table = j.finish();
        return report_dict(table, j.summary());
      });

  m.def("progress_line", [](std::size_t done, std::size_t total, double elapsed) {
    return progress_line({done, total, elapsed});
  });

  m.def("run_sweep",
        [](const SweepPlan& p, const std::string& out_dir, unsigned jobs, bool keep_logs, const py::object& progress) {
          SweepOptions options;
          options.out_dir = out_dir;
          options.jobs = jobs;
          options.shard = p.shard();
          options.keep_logs = keep_logs;
          LatestProgress<SweepProgress> latest;
          const auto on_progress = [&latest](const SweepProgress& sp) { latest.post(sp); };
          const auto poll = [&] {
            if (progress.is_none()) return;
            if (const auto sp = latest.take()) progress(sp->done, sp->total, sp->elapsed_s);
          };
          const SweepReport r = call_interruptible(
              [&](const std::atomic<bool>* stop) { return run_sweep(p.spec(), options, stop, on_progress); }, poll);
          poll();
          py::dict d = report_dict(r.table, r.summary);
          d["ran"] = r.ran;
          d["resumed"] = r.resumed;
          d["jobs"] = r.jobs;
          d["elapsed_s"] = r.elapsed_s;
          return d;
        },
        py::arg("plan"), py::arg("out_dir"), py::arg("jobs"), py::arg("keep_logs"), py::arg("progress"),
        "ehagp sweep on this machine's threads; progress(done, total, elapsed_s) is called from this thread.");
}

}  // namespace ehagp::python
