#include "io/checkpoint.hpp"

#include <bit>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/content_hash.hpp"
#include "io/atomic_file.hpp"

namespace sphst {
namespace {

constexpr std::string_view format_line = "sphst-checkpoint/1";
constexpr const char* native_byte_order = std::endian::native == std::endian::little ? "little" : "big";

template <class T>
std::string_view bytes_of(const std::vector<T>& array) {
  return {reinterpret_cast<const char*>(array.data()), array.size() * sizeof(T)};
}

// fn("particles.<name>" or "rates.<name>", array) over every array of the state, in file order.
template <int Dim, class P, class R, class Fn>
void for_each_state_array(P& particles, R& rates, Fn&& fn) {
  static_assert(sizeof(Vec<Dim>) == Dim * sizeof(Real), "vectors are stored as Dim packed reals");
  particles.for_each_array([&](const char* name, auto& array) { fn(std::string("particles.") + name, array); });
  rates.for_each_array([&](const char* name, auto& array) { fn(std::string("rates.") + name, array); });
}

}  // namespace

std::filesystem::path checkpoint_file_name(Index step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%06lld.ckpt", static_cast<long long>(step));
  return name;
}

Index step_of_output_file(const std::filesystem::path& name, const std::string& prefix, const std::string& extension) {
  const std::string s = name.filename().string();
  if (s.size() <= prefix.size() + extension.size() || !s.starts_with(prefix) || !s.ends_with(extension)) return -1;
  const std::string digits = s.substr(prefix.size(), s.size() - prefix.size() - extension.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) return -1;
  return std::stoll(digits);
}

template <int Dim>
void write_checkpoint(const std::filesystem::path& file, const RunCursor& cursor, const Particles<Dim>& particles,
                      const Rates<Dim>& rates) {
  nlohmann::ordered_json header = {{"dim", Dim},
                                   {"real", real_name()},
                                   {"byte_order", native_byte_order},
                                   {"particles", particles.owned},
                                   {"walls", particles.walls},
                                   {"step", cursor.step},
                                   {"t", cursor.t},  // JSON numbers round-trip exactly
                                   {"initial_kinetic_energy", cursor.initial_kinetic_energy},
                                   {"max_acceleration", rates.max_acceleration},
                                   {"wall_seconds", cursor.wall_seconds},
                                   {"stage_seconds", cursor.stage_seconds},
                                   {"neighbour_list_builds", cursor.neighbour_list_builds},
                                   {"scene_hash", cursor.scene_hash},
                                   {"diagnostics_bytes", cursor.diagnostics_bytes}};
  header["particle_files"] = nlohmann::ordered_json::array();
  for (const auto& entry : cursor.particle_files)
    header["particle_files"].push_back({{"time", entry.time}, {"file", entry.file.string()}});
  header["arrays"] = nlohmann::ordered_json::array();
  ContentHash hash;
  for_each_state_array<Dim>(particles, rates, [&](const std::string& name, const auto& array) {
    header["arrays"].push_back({{"name", name}, {"bytes", bytes_of(array).size()}});
    hash.add(bytes_of(array));
  });
  header["blob_hash"] = hash.hex();

  const std::filesystem::path temporary = temporary_sibling(file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << format_line << '\n' << header.dump() << '\n';
    for_each_state_array<Dim>(particles, rates, [&](const std::string&, const auto& array) {
      const std::string_view bytes = bytes_of(array);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  commit_temporary(temporary, file);
}

CheckpointFile::CheckpointFile(std::filesystem::path file, int dim) : file_(std::move(file)) {
  std::ifstream in(file_, std::ios::binary);
  if (!in) throw CheckpointError(file_, "cannot open the checkpoint");
  std::string first, header_line;
  std::getline(in, first);
  if (first != format_line) throw CheckpointError(file_, "not a checkpoint (the first line is not \"sphst-checkpoint/1\")");
  std::getline(in, header_line);
  blob_offset_ = static_cast<std::uintmax_t>(in.tellg());
  try {
    const nlohmann::json header = nlohmann::json::parse(header_line);
    const auto expect = [&](const char* key, const auto& wanted, const std::string& why) {
      if (header.at(key) != wanted) throw CheckpointError(file_, "'" + std::string(key) + "' is " + header.at(key).dump() + ", " + why);
    };
    expect("dim", dim, "the scene has dim = " + std::to_string(dim));
    expect("real", real_name(), std::string("this program computes in ") + real_name());
    expect("byte_order", native_byte_order, std::string("this machine is ") + native_byte_order + "-endian");
    particles_ = header.at("particles").get<Index>();
    walls_ = header.value("walls", Index{0});  // absent before walls existed
    max_acceleration_ = header.at("max_acceleration").get<Real>();
    cursor_.step = header.at("step").get<Index>();
    cursor_.t = header.at("t").get<Real>();
    cursor_.initial_kinetic_energy = header.at("initial_kinetic_energy").get<Real>();
    cursor_.wall_seconds = header.at("wall_seconds").get<double>();
    cursor_.stage_seconds = header.at("stage_seconds").get<std::map<std::string, double>>();
    cursor_.neighbour_list_builds = header.at("neighbour_list_builds").get<Index>();
    cursor_.scene_hash = header.at("scene_hash").get<std::string>();
    cursor_.diagnostics_bytes = header.at("diagnostics_bytes").get<std::uintmax_t>();
    for (const auto& entry : header.at("particle_files"))
      cursor_.particle_files.push_back({entry.at("time").get<Real>(), entry.at("file").get<std::string>()});
    for (const auto& array : header.at("arrays"))
      arrays_.push_back({array.at("name").get<std::string>(), array.at("bytes").get<std::uintmax_t>()});
    blob_hash_ = header.at("blob_hash").get<std::string>();
  } catch (const nlohmann::json::exception& error) {
    throw CheckpointError(file_, std::string("malformed header: ") + error.what());
  }
  if (particles_ <= 0 || walls_ < 0 || cursor_.step < 0)
    throw CheckpointError(file_, "malformed header: no particles, a negative wall count or a negative step");
  std::uintmax_t expected_size = blob_offset_;
  for (const ArrayRecord& array : arrays_) expected_size += array.bytes;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file_, ec);
  if (ec || size != expected_size)
    throw CheckpointError(file_, "the file holds " + std::to_string(size) + " bytes, its header describes " +
                                     std::to_string(expected_size) + " (truncated or corrupt)");
}

template <int Dim>
void CheckpointFile::read_arrays(Particles<Dim>& particles, Rates<Dim>& rates) const {
  std::ifstream in(file_, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(blob_offset_));
  ContentHash hash;
  std::size_t next = 0;
  for_each_state_array<Dim>(particles, rates, [&](const std::string& name, auto& array) {
    using T = typename std::decay_t<decltype(array)>::value_type;
    const std::uintmax_t needed = array.size() * sizeof(T);
    if (next >= arrays_.size() || arrays_[next].name != name)
      throw CheckpointError(file_, "array " + std::to_string(next) + " should be '" + name + "', the file has " +
                                       (next < arrays_.size() ? "'" + arrays_[next].name + "'" : "no more arrays"));
    if (arrays_[next].bytes != needed)
      throw CheckpointError(file_, "array '" + name + "' holds " + std::to_string(arrays_[next].bytes) +
                                       " bytes, the scene's models need " + std::to_string(needed) +
                                       " (written for another scene?)");
    in.read(reinterpret_cast<char*>(array.data()), static_cast<std::streamsize>(needed));
    hash.add(bytes_of(array));
    ++next;
  });
  if (next != arrays_.size()) throw CheckpointError(file_, "unexpected array '" + arrays_[next].name + "'");
  if (!in) throw CheckpointError(file_, "cannot read the arrays");
  if (hash.hex() != blob_hash_) throw CheckpointError(file_, "the arrays do not match their hash (corrupt file)");
  rates.max_acceleration = max_acceleration_;
}

template void write_checkpoint<2>(const std::filesystem::path&, const RunCursor&, const Particles<2>&, const Rates<2>&);
template void write_checkpoint<3>(const std::filesystem::path&, const RunCursor&, const Particles<3>&, const Rates<3>&);
template void CheckpointFile::read_arrays<2>(Particles<2>&, Rates<2>&) const;
template void CheckpointFile::read_arrays<3>(Particles<3>&, Rates<3>&) const;

}  // namespace sphst
