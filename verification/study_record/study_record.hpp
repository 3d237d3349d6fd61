#pragma once
// The record every study program keeps in its output folder (reports/SCHEMA.md): OUT_DIR/
// provenance.json names the study, the command, the build (the provenance of a run's
// summary.json), each result table with the columns that identify a row, and whether the study
// finished, with the build's physics fingerprint (run/physics_fingerprint.hpp: about 0.2 s of
// short runs at the start). Written as "running" when the study starts and "complete" by complete(), so a
// report never takes an interrupted study's partial tables for results.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace sphst::cases {

struct StudyTable {
  std::string file;               // e.g. "equilibrium_rod_summary.csv"
  std::vector<std::string> keys;  // the columns that identify a row (compare.py matches on them)
  std::string rows;               // what one row is, in words
};

class StudyRecord {
 public:
  // Creates OUT_DIR and writes provenance.json with status "running".
  StudyRecord(std::filesystem::path dir, std::string study, int argc, char** argv, std::vector<StudyTable> tables);
  // Rewrites provenance.json with status "complete", the finish time and the wall seconds.
  void complete();

 private:
  void write(const char* status) const;

  std::filesystem::path dir_;
  std::string study_, command_, started_, fingerprint_;
  std::vector<StudyTable> tables_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sphst::cases
