// Runs the packet fuzz check over every file of the given corpus folders (the default build's
// stand-in for libFuzzer), and with `--write DIR` writes the seed corpus: valid packets of both
// kinds and characteristic near-misses.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "packet_fuzz_check.hpp"
#include "telos/hardware/crc32.hpp"

namespace fs = std::filesystem;
using telos::hardware::CommandPacket;
using telos::hardware::StatePacket;

namespace {

void write(const fs::path& dir, const std::string& name, const std::vector<std::uint8_t>& b) {
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

template <class Bytes>
std::vector<std::uint8_t> vec(const Bytes& b) {
  return {b.begin(), b.end()};
}

void resign(std::vector<std::uint8_t>* b) {
  const std::size_t n = b->size() - 4;
  const std::uint32_t crc = telos::hardware::crc32(std::span<const std::uint8_t>(b->data(), n));
  for (int i = 0; i < 4; ++i) (*b)[n + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

void write_seeds(const fs::path& dir) {
  fs::create_directories(dir);
  CommandPacket c;
  c.sequence = 1;
  c.tick = 0;
  c.velocity = {0.1, 0, 0, 0, 0, -0.05};
  write(dir, "command-joint", vec(telos::hardware::encode_command(c)));
  c.mode = telos::hardware::CommandMode::kCartesian;
  c.flags = telos::hardware::command_flags::kStop;
  c.sequence = 0xFFFFFFFF;
  c.tick = -1;
  write(dir, "command-cartesian-stop", vec(telos::hardware::encode_command(c)));
  StatePacket s;
  s.sequence = 42;
  s.command_sequence = 41;
  s.tick_echo = 40;
  s.joint_angle = {4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233};
  s.status = telos::hardware::driver_status::kWatchdog;
  write(dir, "state", vec(telos::hardware::encode_state(s)));

  auto b = vec(telos::hardware::encode_command(c));
  b[4] = 2;
  resign(&b);
  write(dir, "command-version-2", b);
  b = vec(telos::hardware::encode_command(c));
  b[12] = 7;
  resign(&b);
  write(dir, "command-bad-mode", b);
  b = vec(telos::hardware::encode_command(c));
  b.resize(60);
  write(dir, "command-truncated", b);
  b = vec(telos::hardware::encode_state(s));
  b.push_back(0);
  write(dir, "state-too-long", b);
  b = vec(telos::hardware::encode_state(s));
  b[24 + 7] = 0x7F;  // joint 1's top bytes → NaN
  b[24 + 6] = 0xF8;
  resign(&b);
  write(dir, "state-nan", b);
  write(dir, "empty", {});
  write(dir, "magic-only", {'T', 'L', 'S', 'T'});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--write") {
    write_seeds(argv[2]);
    return 0;
  }
  std::size_t files = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<fs::path> paths;
    for (const auto& e : fs::directory_iterator(argv[i])) paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      std::ifstream in(p, std::ios::binary);
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                            std::istreambuf_iterator<char>());
      telos::hardware::fuzz::check_with_resigned(bytes);
      ++files;
    }
  }
  std::printf("checked %zu corpus files\n", files);
  return files > 0 ? 0 : 1;
}
