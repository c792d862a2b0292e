// A results file carries its own checksum (issue 16 item 10): HDF5 leaves the first bytes of a
// file with a user block to the application, so maic writes the file with a 512-byte user
// block and, before the bytes reach the disk, puts there a line with the XXH3-128 of every byte
// after the block and their count. A reader checks the line before HDF5 parses anything: a damaged
// file (a flipped byte, a truncation) is an error naming the file, never a crash inside HDF5
// or wrong numbers. h5py and the HDF5 tools read such files unchanged.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace maic::h5 {

inline constexpr std::size_t kSealBlock = 512;  // the user block's size (a power of 2, >= 512)

// Prepends the user block with the checksum line to `image`, the bytes of an HDF5 file made
// with a user block of kSealBlock bytes as HDF5's core driver returns them (H5Fget_file_image
// leaves the user block out; the superblock already counts it). Throws maic::Error if the
// image is not an HDF5 file.
void seal_image(std::string& image);

// For `maic seal`: rewrites the checksum line of a results file changed on purpose after maic
// wrote it (h5py keeps the user block when it appends), or written by another program with a
// user block of kSealBlock bytes (h5py.File(..., userblock_size=512)). maic::Error when there
// is no HDF5 file behind such a block (a file without one is rewritten by rerunning its
// workflow).
void reseal_file(const std::filesystem::path& file);

// Checks `file` before HDF5 opens it. Throws maic::Error naming the file when it is missing,
// unreadable, damaged (the checksum or the byte count differ), or has no checksum: an HDF5 file
// without one (from a maic before sealing, or another program) could crash HDF5 if damaged, and
// rerunning its workflow rewrites it (from the cache, quickly).
void verify_sealed(const std::filesystem::path& file);

}  // namespace maic::h5
