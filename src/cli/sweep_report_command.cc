// `slipstream sweep report`: per strategy and parameter set, the finish and contact rates,
// contacts, time / free lap percentiles; and each set against the baseline on the same scenarios.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.h"
#include "common/input_error.h"
#include "eval/sweep_summary.h"
#include "io/results_db.h"

namespace slipstream::cli {
namespace {

struct ReportState {
  std::string db;
  bool report_json = false;
};

// The races that gave no result, the first 20 of them.
void PrintErrors(const std::vector<RaceError>& errors) {
  if (errors.empty()) return;
  fmt::print("| failed race | set | how it ended |\n|---|---|---|\n");
  for (std::size_t i = 0; i < errors.size() && i < 20; ++i) {
    const RaceError& e = errors[i];
    fmt::print("| {} | {} | {} |\n", e.scenario,
               e.params.empty() ? e.strategy : e.strategy + " " + e.params, HowItEnded(e));
  }
  if (errors.size() > 20) fmt::print("and {} more (--json lists all)\n", errors.size() - 20);
  fmt::print("\n`sweep --retry-errors` with the sweep's own options runs them again.\n\n");
}

int RunReport(const ReportState& state) {
  if (!std::filesystem::exists(state.db)) {
    throw InputError(fmt::format("--db {}: no such file", state.db));
  }
  ResultsDb db(state.db);
  const std::vector<RaceRow> rows = db.Rows();
  const std::vector<RaceError> errors = db.Errors();
  if (rows.empty() && errors.empty()) {
    throw InputError(fmt::format("--db {}: no races stored yet", state.db));
  }
  const std::vector<SetSummary> sets = SummarizeSets(rows);
  const std::vector<SetComparison> comparisons = CompareSets(rows);
  std::set<std::string> versions;
  for (const RaceRow& r : rows) versions.insert(r.version);
  for (const RaceError& e : errors) versions.insert(e.version);
  if (state.report_json) {
    nlohmann::ordered_json j;
    j["db"] = state.db;
    j["races"] = rows.size();
    j["versions"] = versions;
    j["sets"] = nlohmann::ordered_json::array();
    for (const SetSummary& s : sets) {
      j["sets"].push_back(
          {{"strategy", s.strategy},
           {"params", s.params},
           {"races", s.races},
           {"finishRate", s.finish_rate},
           {"contactRate", s.contact_rate},
           {"meanContacts", s.mean_contacts},
           {"meanOvertakes", s.mean_overtakes},
           {"timeOverFreeLap", {{"p50", s.p50}, {"p90", s.p90}, {"worst", s.worst}}}});
    }
    j["errors"] = nlohmann::ordered_json::array();
    for (const RaceError& e : errors) {
      j["errors"].push_back({{"scenario", e.scenario},
                             {"strategy", e.strategy},
                             {"params", e.params},
                             {"exitStatus", e.exit_status},
                             {"signal", e.signal},
                             {"timedOut", e.timed_out},
                             {"message", e.message},
                             {"version", e.version}});
    }
    j["comparisons"] = nlohmann::ordered_json::array();
    for (const SetComparison& c : comparisons) {
      j["comparisons"].push_back({{"strategy", c.strategy},
                                  {"params", c.params},
                                  {"baselineStrategy", sets[0].strategy},
                                  {"baselineParams", sets[0].params},
                                  {"pairedScenarios", c.paired},
                                  {"meanDeltaTimeOverFreeLap", c.mean_delta},
                                  {"faster", c.faster},
                                  {"slower", c.slower},
                                  {"meanDeltaContacts", c.contact_delta}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  auto name = [](const std::string& strategy, const std::string& params) {
    return params.empty() ? strategy : strategy + " " + params;
  };
  fmt::print("{}: {} races ({}){}\n\n", state.db, rows.size(),
             fmt::format("{}", fmt::join(versions, ", ")),
             errors.empty() ? "" : fmt::format(", {} stored as errors", errors.size()));
  PrintErrors(errors);
  if (rows.empty()) return 0;
  fmt::print(
      "| set | races | finished | with contact | contacts/race | overtakes/race | "
      "time/free p50 | p90 | worst |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const SetSummary& s : sets) {
    fmt::print("| {} | {} | {:.0f} % | {:.0f} % | {:.2f} | {:.2f} | {:.4f} | {:.4f} | {:.4f} |\n",
               name(s.strategy, s.params), s.races, 100.0 * s.finish_rate, 100.0 * s.contact_rate,
               s.mean_contacts, s.mean_overtakes, s.p50, s.p90, s.worst);
  }
  if (!comparisons.empty()) {
    fmt::print("\nagainst {} (same scenarios, both finished):\n",
               name(sets[0].strategy, sets[0].params));
    for (const SetComparison& c : comparisons) {
      fmt::print(
          "  {}: {} scenarios, time/free lap {:+.4f} on average, faster on {}, slower on "
          "{}; contacts/race {:+.2f}\n",
          name(c.strategy, c.params), c.paired, c.mean_delta, c.faster, c.slower, c.contact_delta);
    }
  }
  return 0;
}

}  // namespace

Command AddSweepReportCommand(CLI::App& sweep) {
  auto state = std::make_shared<ReportState>();
  CLI::App* report = sweep.add_subcommand(
      "report",
      "Per strategy/parameter set: finish and contact rates, contacts, time / free "
      "lap percentiles; and each set against the baseline (the default parameters, "
      "paper strategy) on the same scenarios");
  report->add_option("--db", state->db, "the results database")->required();
  report->add_flag("--json", state->report_json, "print JSON");
  return {report, [state] { return RunReport(*state); }};
}

}  // namespace slipstream::cli
