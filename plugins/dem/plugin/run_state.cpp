// Checkpoint files of dem.device (run_state.hpp): a header line, the XXH3-128 of the body and
// its length, then the body: the parameter key, the plugin's run state, the granular sums and
// the engine's own checkpoint (System::save), all binary (engine/binary_io.hpp). The checksum
// makes a damaged checkpoint an error instead of a restart from wrong data (issue 16 item 8: a
// checkpoint with 8 flipped bytes was accepted and the restarted run differed).
#include "plugin/run_state.hpp"

#include <xxhash.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "engine/binary_io.hpp"
#include "maic/errors.hpp"

namespace maic::dem_plugin {

namespace {

namespace bin = dem::bin;
constexpr char kMagic[] = "MAIC dem.device checkpoint 4\n";  // 3: mixing; 4: checksum
constexpr char kMagicStem[] = "MAIC dem.device checkpoint ";
constexpr std::size_t kDigestBytes = 16 + 8;  // XXH3-128 (high, low) and the body's length

std::string digest_of(const std::string& body) {
  const XXH128_hash_t h = XXH3_128bits(body.data(), body.size());
  std::ostringstream os(std::ios::binary);
  bin::write_pod(os, static_cast<std::uint64_t>(h.high64));
  bin::write_pod(os, static_cast<std::uint64_t>(h.low64));
  bin::write_pod(os, static_cast<std::uint64_t>(body.size()));
  return os.str();
}

void write_nested(std::ostream& os, const std::vector<std::vector<double>>& v) {
  bin::write_pod(os, static_cast<std::uint64_t>(v.size()));
  for (const auto& row : v) bin::write_vec(os, row);
}

void read_nested(std::istream& is, std::vector<std::vector<double>>& v) {
  std::uint64_t n = 0;
  bin::read_pod(is, n);
  if (n > (1u << 20)) throw std::runtime_error("dem: corrupt checkpoint");
  v.resize(n);
  for (auto& row : v) bin::read_vec(is, row);
}

void write_mixing(std::ostream& os, const MixingState& m) {
  std::vector<double> x0;
  for (const auto& x : m.x0) x0.insert(x0.end(), {x.x(), x.y(), x.z()});
  bin::write_vec(os, x0);
  bin::write_pod(os, static_cast<std::uint64_t>(m.samples.size()));
  for (const auto& s : m.samples) {
    bin::write_pod(os, s.t);
    bin::write_vec(os, s.mean_disp);
    bin::write_pod(os, s.lacey);
  }
}

void read_mixing(std::istream& is, MixingState& m) {
  std::vector<double> x0;
  bin::read_vec(is, x0);
  if (x0.size() % 3) throw std::runtime_error("dem: corrupt checkpoint");
  m.x0.resize(x0.size() / 3);
  for (std::size_t i = 0; i < m.x0.size(); ++i)
    m.x0[i] = Eigen::Vector3d(x0[3 * i], x0[3 * i + 1], x0[3 * i + 2]);
  std::uint64_t n = 0;
  bin::read_pod(is, n);
  if (n > (1u << 26)) throw std::runtime_error("dem: corrupt checkpoint");
  m.samples.resize(n);
  for (auto& s : m.samples) {
    bin::read_pod(is, s.t);
    bin::read_vec(is, s.mean_disp);
    bin::read_pod(is, s.lacey);
  }
}

// The body of a checkpoint file after its header, once its length and checksum match.
std::string checked_body(const std::filesystem::path& file, const Location& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where, "restart_from: cannot open " + file.string());
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(where, "restart_from: cannot read " + file.string());
  const std::size_t head = sizeof kMagic - 1;
  if (data.compare(0, head, kMagic) != 0) {
    if (data.compare(0, sizeof kMagicStem - 1, kMagicStem) == 0)
      throw InputError(where, "restart_from: " + file.string() +
                                  " is a checkpoint of an older maic (format " +
                                  data.substr(sizeof kMagicStem - 1, 1) +
                                  "; this one reads format 4): rerun without restart_from");
    throw InputError(where, "restart_from: " + file.string() +
                                " is not a dem.device checkpoint (checkpoint_every writes them)");
  }
  if (data.size() < head + kDigestBytes)
    throw InputError(where, "restart_from: " + file.string() + " is truncated");
  std::string body = data.substr(head + kDigestBytes);
  if (digest_of(body) != data.substr(head, kDigestBytes))
    throw InputError(where, "restart_from: " + file.string() +
                                " is damaged: its checksum or length does not match its "
                                "contents (a truncated or altered file); restart from another "
                                "checkpoint or rerun without restart_from");
  return body;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const std::string& key, const RunState& st,
                      const dem::GranularStateAverage& granular, const dem::System& sys) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  std::ostringstream os(std::ios::binary);
  {
    bin::write_str(os, key);
    bin::write_pod(os, static_cast<std::int64_t>(st.step));
    bin::write_pod(os, static_cast<std::uint64_t>(st.samples.size()));
    for (const auto& s : st.samples) {
      bin::write_pod(os, s.t);
      write_nested(os, s.number_density);
      bin::write_vec(os, s.mean_speed);
      bin::write_vec(os, s.mean_omega);
    }
    bin::write_pod(os, static_cast<std::uint64_t>(st.snaps.size()));
    for (const auto& s : st.snaps) {
      bin::write_pod(os, s.t);
      write_nested(os, s.v);
      write_nested(os, s.w);
    }
    bin::write_pod(os, static_cast<std::uint64_t>(st.next_snap));
    bin::write_vec(os, st.frames);
    write_mixing(os, st.mixing);
    granular.save(os);
    sys.save(os);
  }
  {
    const std::string body = os.str();
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("dem.device: cannot write the checkpoint " + tmp.string());
    out.write(kMagic, sizeof kMagic - 1);
    const std::string digest = digest_of(body);
    out.write(digest.data(), static_cast<std::streamsize>(digest.size()));
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
    out.flush();
    if (!out) throw Error("dem.device: writing the checkpoint " + tmp.string() + " failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw Error("dem.device: cannot move the checkpoint to " + file.string() + ": " + ec.message());
}

void read_checkpoint(const std::filesystem::path& file, const std::string& key,
                     const Location& where, RunState& st, dem::GranularStateAverage& granular,
                     dem::System& sys) {
  std::istringstream is(checked_body(file, where), std::ios::binary);
  std::string k;
  try {
    bin::read_str(is, k);
  } catch (const std::runtime_error& e) {
    throw InputError(where, "restart_from: " + file.string() + ": " + e.what());
  }
  if (k != key)
    throw InputError(where, "restart_from: " + file.string() +
                                " was written by a run with other parameters; a restart "
                                "continues the same run (only restart_from, checkpoint_every "
                                "and trajectory_every may differ)");
  try {
    std::int64_t step = 0;
    bin::read_pod(is, step);
    st.step = static_cast<long>(step);
    std::uint64_t n = 0;
    bin::read_pod(is, n);
    if (n > (1u << 26)) throw std::runtime_error("dem: corrupt checkpoint");
    st.samples.resize(n);
    for (auto& s : st.samples) {
      bin::read_pod(is, s.t);
      read_nested(is, s.number_density);
      bin::read_vec(is, s.mean_speed);
      bin::read_vec(is, s.mean_omega);
    }
    bin::read_pod(is, n);
    if (n > (1u << 26)) throw std::runtime_error("dem: corrupt checkpoint");
    st.snaps.resize(n);
    for (auto& s : st.snaps) {
      bin::read_pod(is, s.t);
      read_nested(is, s.v);
      read_nested(is, s.w);
    }
    bin::read_pod(is, n);
    st.next_snap = static_cast<std::size_t>(n);
    bin::read_vec(is, st.frames);
    read_mixing(is, st.mixing);
    granular.load(is);
    sys.load(is);
  } catch (const std::runtime_error& e) {
    throw InputError(where, "restart_from: " + file.string() + ": " + e.what());
  }
}

}  // namespace maic::dem_plugin
