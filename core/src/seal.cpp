#include "seal.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "hash.hpp"
#include "maic/errors.hpp"

namespace maic::h5 {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kMagic = "maic-sealed-hdf5 1 xxh3-128 ";
// HDF5's format signature (HDF5 File Format Specification, sec. II.A): at 0 for a file without
// a user block, else at the block's size.
constexpr std::array<unsigned char, 8> kHdf5Signature = {0x89, 'H',  'D',  'F',
                                                         '\r', '\n', 0x1a, '\n'};

struct Digest {
  std::string hex;
  std::uintmax_t bytes = 0;
};

// The XXH3-128 of the bytes after the user block, read in 1 MiB pieces.
Digest digest_after_block(std::ifstream& in, const fs::path& file) {
  Hasher h;
  Digest d;
  in.seekg(static_cast<std::streamoff>(kSealBlock));
  std::string buf(1 << 20, '\0');
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    h.bytes(buf.data(), n);
    d.bytes += n;
  }
  if (!in.eof()) throw Error("cannot read '" + file.string() + "'");
  d.hex = h.hex();
  return d;
}

// Whether two hex digests are equal, without memcmp or an early exit. libFuzzer's comparison
// tracing reads the operands of a memcmp (as std::string's == makes) and writes them into its
// next inputs: fuzz_stored learned the digest the reader had just computed, wrote it into the
// file, and so reached HDF5's parser with arbitrary bytes behind a valid checksum (where HDF5
// 1.10 crashed; docs/reliability.md). Folded into one word, the digests give it nothing to copy.
bool same_digest(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]);
  return diff == 0;
}

// The whole user block: the checksum line, then NUL bytes. A reader rebuilds it from the line's
// fields and compares all of it, so no byte of the block can change unnoticed.
std::string seal_block(const Digest& d) {
  std::string block = fmt::format("{}{} bytes {}\n", kMagic, d.hex, d.bytes);
  block.resize(kSealBlock, '\0');
  return block;
}

}  // namespace

void seal_image(std::string& image) {
  if (image.size() < kHdf5Signature.size() ||
      std::memcmp(image.data(), kHdf5Signature.data(), kHdf5Signature.size()) != 0)
    throw Error("the image is not an HDF5 file");
  Hasher h;
  h.bytes(image.data(), image.size());
  image.insert(0, seal_block({h.hex(), image.size()}));
}

void reseal_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open '" + file.string() + "'");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error("cannot read '" + file.string() + "'");
  in.close();
  std::string image = data.size() > kSealBlock ? data.substr(kSealBlock) : std::string();
  try {
    seal_image(image);  // checks that HDF5 follows the block
  } catch (const Error&) {
    throw Error("'" + file.string() + "' has no user block of " + std::to_string(kSealBlock) +
                " bytes before its HDF5 data, so its checksum cannot be written in place: rerun "
                "its workflow (or write it with h5py.File(..., userblock_size=512))");
  }
  std::ofstream out(file, std::ios::binary | std::ios::in | std::ios::out);
  out.write(image.data(), static_cast<std::streamsize>(kSealBlock));
  out.flush();
  if (!out) throw Error("cannot write the checksum of '" + file.string() + "'");
}

void verify_sealed(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open '" + file.string() + "'");
  std::string head(kSealBlock, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got >= 8 && std::memcmp(head.data(), kHdf5Signature.data(), 8) == 0)
    throw Error("'" + file.string() +
                "' has no maic checksum (written by a maic before results were sealed, or by "
                "another program), so a damage in it cannot be told from data: rerun its "
                "workflow to rewrite it (unchanged nodes come from the cache)");
  in.clear();
  if (got < kSealBlock || head.compare(0, kMagic.size(), kMagic) != 0)
    throw Error("'" + file.string() + "' is not an HDF5 file maic can read (no HDF5 signature, " +
                "no maic checksum): damaged, or not a results file");
  const std::size_t end = head.find('\n');
  std::string hex;
  std::uintmax_t bytes = 0;
  const std::string fields =
      head.substr(kMagic.size(), end == std::string::npos ? 0 : end - kMagic.size());
  char hexbuf[33] = {};
  if (std::sscanf(fields.c_str(), "%32s bytes %ju", hexbuf, &bytes) != 2)
    throw Error("'" + file.string() + "' is damaged: its checksum line is unreadable");
  hex = hexbuf;
  if (seal_block({hex, bytes}) != head)
    throw Error("'" + file.string() + "' is damaged: its header block was altered");
  const Digest d = digest_after_block(in, file);
  if (d.bytes != bytes)
    throw Error(
        fmt::format("'{}' is damaged: {} bytes after its header, written with {} "
                    "(truncated or appended to); rerun the workflow to rewrite it",
                    file.string(), d.bytes, bytes));
  if (!same_digest(d.hex, hex))
    throw Error(
        fmt::format("'{}' is damaged: the checksum of its {} bytes is {}, written as {}; "
                    "rerun the workflow to rewrite it",
                    file.string(), d.bytes, d.hex, hex));
}

}  // namespace maic::h5
