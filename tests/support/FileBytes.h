#pragma once
// Whole files as bytes, for tests that write inputs and read outputs.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace coalesce::tests {

inline std::string readFileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Replaces the file (or makes it).
inline void writeFileBytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

} // namespace coalesce::tests
