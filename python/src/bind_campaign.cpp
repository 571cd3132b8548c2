// Campaigns from Python (docs/campaigns.md): RunCampaign into a folder, the GIL released, and
// its run table as columns (metrics float64, index int64, seed uint64, passed bool arrays; text
// as lists; the drawn parameters as their YAML text, made numbers in scenarios.py) that
// pandas.DataFrame takes.
#include "orbitank/campaign/campaign_runner.hpp"
#include "orbitank/campaign/campaign_summary.hpp"
#include "py_common.hpp"
#include "py_interrupt.hpp"
#include "py_params.hpp"

namespace orbitank::python {
namespace {

CampaignSpec SpecArg(py::handle spec, const std::vector<std::string>& sets) {
  if (py::isinstance<py::dict>(spec)) {
    if (!sets.empty()) throw py::value_error("sets: put the keys into the dict");
    YAML::Emitter e;
    e << ToYaml(spec, "");
    return LoadCampaignSpecString(e.c_str(), kDictSource, ".");
  }
  return LoadCampaignSpec(spec.cast<std::string>(), sets);
}

/// A column of every row: values from get (NaN when absent).
template <class T = double, class Get>
py::array_t<T> NumberColumn(const std::vector<RunRow>& rows, Get get) {
  py::array_t<T> a(static_cast<py::ssize_t>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) a.mutable_data()[i] = get(rows[i]);
  return a;
}

py::dict Table(const std::vector<RunRow>& rows) {
  py::dict t;
  py::list id, status, verdict, message;
  for (const auto& r : rows) {
    id.append(r.id);
    status.append(r.status);
    verdict.append(r.Verdict());
    message.append(r.message);
  }
  t["index"] = NumberColumn<std::int64_t>(rows, [](const RunRow& r) { return r.index; });
  t["id"] = id;
  t["seed"] = NumberColumn<std::uint64_t>(rows, [](const RunRow& r) { return r.seed; });
  t["status"] = status;
  t["verdict"] = verdict;
  t["passed"] = NumberColumn<bool>(rows, [](const RunRow& r) { return r.passed; });
  t["message"] = message;
  if (rows.empty()) return t;
  for (const auto& p : rows.front().params) {
    py::list text;
    for (const auto& r : rows) text.append(r.ParamText(p.key));
    t[("param." + p.key).c_str()] = text;
  }
  for (const auto& [name, v] : rows.front().applied)
    t[("applied." + name).c_str()] =
        NumberColumn(rows, [&name](const RunRow& r) { return r.Applied(name); });
  for (const auto& [name, v] : rows.front().metrics)
    t[name.c_str()] = NumberColumn(rows, [&name](const RunRow& r) { return r.Metric(name); });
  t["wall_time"] = NumberColumn(rows, [](const RunRow& r) { return r.wall_time; });
  return t;
}

py::dict RunCampaignPy(py::handle spec, const std::string& out_dir, int jobs,
                       const std::vector<std::string>& sets) {
  const CampaignSpec s = SpecArg(spec, sets);
  CampaignOptions o;
  o.out_dir = out_dir;
  o.jobs = jobs;
  CampaignOutcome outcome;
  RunInterruptible([&](const std::atomic<bool>* interrupt) {
    o.interrupt = interrupt;
    outcome = RunCampaign(s, o);
  });
  py::dict d;
  d["table"] = Table(outcome.rows);
  d["summary_json"] = CampaignSummaryJson(outcome.summary);
  d["out_dir"] = out_dir;
  d["warnings"] = outcome.warnings;
  d["executed"] = outcome.executed;
  d["wall"] = outcome.wall;
  return d;
}

}  // namespace

void BindCampaign(py::module_& m) {
  m.def("_run_campaign", &RunCampaignPy, py::arg("spec"), py::arg("out_dir"), py::arg("jobs") = 0,
        py::arg("sets") = std::vector<std::string>());
  m.def("builtin_campaigns", &BuiltinCampaignNames);
}

}  // namespace orbitank::python
