#pragma once
// The result files of a run, shared by argus-sim and argus-launch:
//   DIR/scenario.yaml (the scenario as read) and, per system,
//   DIR/<system>/demands.csv, DIR/<system>/sensors.csv, DIR/<system>/summary.json.
// Numbers are printed with a fixed format so that equal runs give byte-identical files.

#include "argus/scenario/scenario.hpp"
#include "argus/sim/episode.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace argus {

std::string demands_csv(const EpisodeResult& result, const Scenario& scenario);
std::string sensors_csv(const EpisodeResult& result, const Scenario& scenario);
std::string summary_json(const EpisodeResult& result, const Scenario& scenario, const SystemSpec& system,
                         std::uint64_t seed);

// Writes the three files of every result under `out_dir`. Each system directory is written
// beside its final name and renamed into place, so a failure never leaves a half-written
// system directory behind.
// Before a run, once its input is accepted: creates `out_dir` (empty) or throws InputError when
// it cannot be a directory Argus writes in (a file stands there or on its way, it cannot be
// made, it is not writable). A run refused for its input has not got this far: it writes nothing.
void prepare_output_dir(const std::filesystem::path& out_dir);

// The same for a file Argus will write (a policy, an optimised scenario): its directory is made
// and checked, and the file itself must not be a directory.
void prepare_output_file(const std::filesystem::path& file);

void write_results(const std::filesystem::path& out_dir, const Scenario& scenario,
                   const std::vector<EpisodeResult>& results, std::uint64_t seed);

}  // namespace argus

namespace argus {

// One line of the summary table: what summary.json holds of a system's run.
struct SummaryRow {
  std::string system;
  size_t demands = 0;
  EpisodeSummary summary;
};
SummaryRow summary_row(const EpisodeResult& result);
// Reads DIR/<system>/summary.json back (as argus-launch's agents wrote it); throws naming the file.
SummaryRow read_summary(const std::filesystem::path& summary_json);

// A plain-text table of each system's mean and min normalized visibility and v_c.
std::string summary_table(const std::vector<SummaryRow>& rows);
std::string summary_table(const std::vector<EpisodeResult>& results);

}  // namespace argus
