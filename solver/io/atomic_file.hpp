#pragma once
// Output files appear whole or not at all: each is written to a temporary sibling and then
// renamed over its final name, so an interrupted or failing run never leaves a truncated file.
#include <filesystem>
#include <string_view>

namespace sphst {

// The temporary name used while `path` is being written.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Moves a finished temporary file to its final name; throws std::runtime_error naming both.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

// Writes `content` to `path` atomically; throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace sphst
