#include "study_record.hpp"

#include <omp.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "core/types.hpp"
#include "io/atomic_file.hpp"
#include "run/physics_fingerprint.hpp"
#include "sphst/build_info.hpp"

namespace sphst::cases {
namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

StudyRecord::StudyRecord(std::filesystem::path dir, std::string study, int argc, char** argv,
                         std::vector<StudyTable> tables)
    : dir_(std::move(dir)), study_(std::move(study)), started_(utc_now()), fingerprint_(physics_fingerprint().hash),
      tables_(std::move(tables)), start_(std::chrono::steady_clock::now()) {
  for (int i = 0; i < argc; ++i) {
    if (i > 0) command_ += ' ';
    command_ += argv[i];
  }
  std::filesystem::create_directories(dir_);
  write("running");
}

void StudyRecord::complete() { write("complete"); }

void StudyRecord::write(const char* status) const {
  nlohmann::ordered_json j;
  j["schema"] = "sphst-study/1";
  j["study"] = study_;
  j["status"] = status;
  j["command"] = command_;
  j["started"] = started_;
  if (std::string(status) == "complete") {
    j["finished"] = utc_now();
    j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  j["provenance"] = {{"sphst_version", build_info::version}, {"git_commit", build_info::git_commit},
                     {"compiler", build_info::compiler},     {"cxx_flags", build_info::cxx_flags},
                     {"build_type", build_info::build_type}, {"real", real_name()},
                     {"threads", omp_get_max_threads()}, {"physics_fingerprint", fingerprint_}};
  j["tables"] = nlohmann::ordered_json::array();
  for (const StudyTable& t : tables_) j["tables"].push_back({{"file", t.file}, {"keys", t.keys}, {"rows", t.rows}});
  write_file_atomically(dir_ / "provenance.json", j.dump(2) + "\n");
}

}  // namespace sphst::cases
