#pragma once
/// \file
/// \brief Which kind of grid file a path holds, from its first bytes (never its name):
/// CGNS files are HDF5 (or, from old tools, ADF) containers with a fixed signature;
/// anything else is left to the PLOT3D reader's own layout detection. Needs no libcgns.

#include <array>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace squall {

enum class grid_file_format { plot3d, cgns };

namespace detail {

/// The HDF5 superblock signature (HDF5 file format specification, section II.A); it sits
/// at byte 0, 512, 1024, 2048, ... (after a user block).
inline constexpr std::array<unsigned char, 8> hdf5_signature{0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

/// ADF, the CGNS container before HDF5: the file opens with the what-string
/// "@(#)ADF Database Version"; cgnslib 3.x writes its first four bytes "@(#)" with the
/// high bit set (c0 a8 a3 a9, seen in files from Debian's libcgns 3.4), so both forms
/// of those four bytes are taken, followed by "ADF Database Version".
inline constexpr const char* adf_signature = "@(#)ADF Database Version";

inline bool is_adf_head(const char* head, std::size_t n) {
  const std::size_t len = std::strlen(adf_signature);
  if (n < len) return false;
  for (std::size_t c = 0; c < 4; ++c) {
    const auto b = static_cast<unsigned char>(head[c]), w = static_cast<unsigned char>(adf_signature[c]);
    if (b != w && b != (w | 0x80u)) return false;
  }
  return std::memcmp(head + 4, adf_signature + 4, len - 4) == 0;
}

}  // namespace detail

/// \brief Whether the file at `path` starts like a CGNS container (HDF5 or ADF). False for
/// a file that cannot be opened (the reader that follows reports that).
inline bool has_cgns_signature(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::array<char, 32> head{};
  f.read(head.data(), head.size());
  if (detail::is_adf_head(head.data(), std::size_t(f.gcount()))) return true;
  for (std::streamoff off : {0, 512, 1024, 2048, 4096}) {
    std::array<char, 8> sig{};
    f.clear();
    f.seekg(off);
    f.read(sig.data(), sig.size());
    if (f.gcount() != 8) return false;
    if (std::memcmp(sig.data(), detail::hdf5_signature.data(), 8) == 0) return true;
  }
  return false;
}

/// \brief The format of a grid file, detected from its content.
inline grid_file_format detect_grid_format(const std::filesystem::path& path) {
  return has_cgns_signature(path) ? grid_file_format::cgns : grid_file_format::plot3d;
}

}  // namespace squall
