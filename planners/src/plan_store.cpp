#include "telos/planners/plan_store.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/planners/plan_cache.hpp"
#include "telos/planners/planner_module.hpp"

#ifndef TELOS_VERSION
#error "TELOS_VERSION must be defined by the build"
#endif

namespace telos::planners {

namespace {

constexpr std::string_view kMagic = "telosPLN";
/// 1: the waypoints only (timed and sampled again on every read); 2: also the waypoint times and
/// every tick's sample, read back as they are.
constexpr std::uint64_t kFormat = 2;
/// The doubles of one stored sample: time, q (6), end-effector position (3) and orientation
/// (x, y, z, w), arc length.
constexpr std::size_t kSampleDoubles = 15;

/// The telos version and the identity of the binary this code is in and of the planner module
/// (their sizes and modification times): a rebuilt program or module never reads the plans of an
/// older build, whose planner may differ.
std::uint64_t build_identity() {
  static const std::uint64_t identity = [] {
    std::uint64_t h = hash_name(TELOS_VERSION);
    // The object holding this code (the program, or a module that links the planners); the
    // program itself when its name (as it was started) does not resolve.
    Dl_info info{};
    struct stat st {};
    const bool found = ::dladdr(reinterpret_cast<void*>(&build_identity), &info) != 0 &&
                       info.dli_fname != nullptr && *info.dli_fname != '\0' &&
                       ::stat(info.dli_fname, &st) == 0;
    if (found || ::stat("/proc/self/exe", &st) == 0) {
      h = mix64(h ^ static_cast<std::uint64_t>(st.st_size));
      h = mix64(h ^ static_cast<std::uint64_t>(st.st_mtim.tv_sec));
      h = mix64(h ^ static_cast<std::uint64_t>(st.st_mtim.tv_nsec));
    }
    // The planner module that would plan (found, not loaded): a rebuilt module is another
    // planner even when the program is not relinked.
    struct stat module {};
    if (const auto path = PlannerModule::locate(); path && ::stat(path->c_str(), &module) == 0) {
      h = mix64(h ^ static_cast<std::uint64_t>(module.st_size));
      h = mix64(h ^ static_cast<std::uint64_t>(module.st_mtim.tv_sec));
      h = mix64(h ^ static_cast<std::uint64_t>(module.st_mtim.tv_nsec));
    }
    return h;
  }();
  return identity;
}

/// A checksum of `bytes` (it guards against damage, not forgery): four independent lanes take
/// eight bytes at a time each (multiply, rotate), so a plan file of ~100 kB, mostly its samples,
/// costs a few instructions per word; the lanes, the tail bytes and the length end in `mix64`.
std::uint64_t checksum(std::string_view bytes) {
  constexpr std::uint64_t kOdd = 0x9e3779b97f4a7c15ULL;
  std::uint64_t lane[4] = {0x51ed27c9a3f4b680ULL, 0x2545f4914f6cdd1dULL, 0x9fb21c651e98df25ULL,
                           0xc2b2ae3d27d4eb4fULL};
  std::size_t i = 0;
  for (; i + 32 <= bytes.size(); i += 32) {
    for (int k = 0; k < 4; ++k) {
      std::uint64_t word = 0;
      std::memcpy(&word, bytes.data() + i + 8 * k, 8);
      lane[k] = std::rotl((lane[k] ^ word) * kOdd, 31);
    }
  }
  std::uint64_t h = mix64(lane[0] ^ mix64(lane[1] ^ mix64(lane[2] ^ mix64(lane[3]))));
  for (; i < bytes.size(); ++i) h = mix64(h ^ static_cast<unsigned char>(bytes[i]));
  return mix64(h ^ bytes.size());
}

/// Reads the whole file at `path` into `bytes` with one `read` per call (a plan file is ~100 kB:
/// no stream buffer, no growing copies; on a virtual machine a `mmap`/`munmap` pair costs more
/// than the copy). False when it cannot be opened (a miss).
bool read_whole_file(const std::filesystem::path& path, std::string& bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  bytes.clear();
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    // A plan is ~100 kB; anything past 64 MiB is not one (and reads as empty: not a plan file).
    constexpr std::size_t kMaxPlanFileBytes = std::size_t{64} << 20;
    const auto size = static_cast<std::size_t>(st.st_size);
    bytes.resize(size <= kMaxPlanFileBytes ? size : 0);
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    bytes.resize(done);  // a file cut short meanwhile reads as truncated
  }
  ::close(fd);
  return true;
}

class Writer {
 public:
  void u64(std::uint64_t x) {
    char b[8];
    std::memcpy(b, &x, 8);
    out_.append(b, 8);
  }
  void f64(double x) { u64(std::bit_cast<std::uint64_t>(x)); }
  void joints(const Joints& q) {
    for (int i = 0; i < q.size(); ++i) f64(q[i]);
  }
  void text(std::string_view s) {
    u64(s.size());
    out_.append(s);
  }
  void raw(std::string_view s) { out_.append(s); }
  [[nodiscard]] const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

/// Reads what `Writer` wrote; every read past the end or of a bad value sets `failed`.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint64_t u64() {
    std::uint64_t x = 0;
    if (in_.size() - pos_ < 8 || pos_ > in_.size()) return fail();
    std::memcpy(&x, in_.data() + pos_, 8);
    pos_ += 8;
    return x;
  }
  double f64() {
    const double x = std::bit_cast<double>(u64());
    if (!std::isfinite(x)) fail();
    return x;
  }
  Joints joints() {
    Joints q;
    f64s(q.data(), 6);
    return q;
  }
  /// `n` finite doubles into `out`, with one bounds check for all of them.
  void f64s(double* out, std::size_t n) {
    if (pos_ > in_.size() || (in_.size() - pos_) / 8 < n) {
      fail();
      return;
    }
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
      std::memcpy(&out[i], in_.data() + pos_ + 8 * i, 8);
      finite = finite && std::isfinite(out[i]);
    }
    pos_ += 8 * n;
    if (!finite) fail();
  }
  std::string text() {
    const std::uint64_t n = u64();
    if (failed_ || n > in_.size() - pos_) return fail(), std::string();
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::string_view raw(std::size_t n) {
    if (n > in_.size() - pos_) return fail(), std::string_view();
    const auto s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] bool at_end() const { return pos_ == in_.size(); }

 private:
  std::uint64_t fail() {
    failed_ = true;
    pos_ = in_.size();
    return 0;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

std::string encode_payload(const PlanResult& result) {
  Writer w;
  w.u64(static_cast<std::uint64_t>(result.status));
  w.u64(result.approach_configuration.has_value() ? 1 : 0);
  w.joints(result.approach_configuration.value_or(Joints::Zero()));
  w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(result.ik_solutions)));
  w.u64(result.iterations);
  w.text(result.message);
  const auto& trajectory = result.trajectory;
  w.u64(trajectory ? 1 : 0);
  if (trajectory) {
    w.u64(trajectory->approach_start());
    w.u64(trajectory->waypoints().size());
    for (const auto& q : trajectory->waypoints()) w.joints(q);
    for (const double t : trajectory->waypoint_times()) w.f64(t);
    w.f64(trajectory->dt());
    w.u64(trajectory->samples().size());
    for (const TrajectoryPoint& p : trajectory->samples()) {
      w.f64(p.time_s);
      w.joints(p.q);
      for (int i = 0; i < 3; ++i) w.f64(p.end_effector.position[i]);
      for (int i = 0; i < 4; ++i) w.f64(p.end_effector.orientation.coeffs()[i]);
      w.f64(p.arc_length_m);
    }
  }
  return w.bytes();
}

/// The stored trajectory after its header (approach start and waypoint count, already read), or
/// null with `why` set. Its dt must be the request's: the key covers it, so anything else is a
/// damaged file.
std::shared_ptr<const ReferenceTrajectory> decode_trajectory(Reader& r,
                                                             std::uint64_t approach_start,
                                                             std::uint64_t count,
                                                             const PlanRequest& request,
                                                             std::string& why) {
  std::vector<Joints> waypoints(count);
  for (auto& q : waypoints) q = r.joints();
  std::vector<double> times(count);
  r.f64s(times.data(), times.size());
  const double dt = r.f64();
  const std::uint64_t samples = r.u64();
  if (r.failed() || dt != request.timing.dt_s || times.front() != 0.0) {
    why = "truncated or non-finite waypoints";
    return nullptr;
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] >= times[i - 1])) {
      why = "waypoint times decrease";
      return nullptr;
    }
  }
  const auto ticks = static_cast<std::uint64_t>(std::ceil(times.back() / dt - 1e-9));
  if (samples != ticks + 1) {
    why = "bad sample count";
    return nullptr;
  }
  std::vector<TrajectoryPoint> points(samples);
  double v[kSampleDoubles];
  for (std::size_t k = 0; k < points.size(); ++k) {
    r.f64s(v, kSampleDoubles);
    if (r.failed() || v[0] != std::min(static_cast<double>(k) * dt, times.back())) {
      why = "truncated, non-finite or mistimed samples";
      return nullptr;
    }
    TrajectoryPoint& p = points[k];
    p.time_s = v[0];
    p.q = Eigen::Map<const Joints>(v + 1);
    p.end_effector.position = Eigen::Map<const Vec3>(v + 7);
    p.end_effector.orientation.coeffs() = Eigen::Map<const Eigen::Vector4d>(v + 10);
    p.arc_length_m = v[14];
  }
  return std::make_shared<const ReferenceTrajectory>(ReferenceTrajectory::restore(
      std::move(waypoints), std::move(times), approach_start, dt, std::move(points)));
}

/// The plan in `payload`, or nothing with `why` set.
std::optional<PlanResult> decode_payload(std::string_view payload, const PlanRequest& request,
                                         std::string& why) {
  Reader r(payload);
  PlanResult result;
  const std::uint64_t status = r.u64();
  if (status > static_cast<std::uint64_t>(PlanStatus::kNoPath)) {
    why = "bad plan status";
    return std::nullopt;
  }
  result.status = static_cast<PlanStatus>(status);
  const bool has_approach = r.u64() == 1;
  const Joints approach = r.joints();
  if (has_approach) result.approach_configuration = approach;
  result.ik_solutions = static_cast<int>(static_cast<std::int64_t>(r.u64()));
  result.iterations = static_cast<std::uint32_t>(r.u64());
  result.message = r.text();
  if (r.u64() == 1) {
    const std::uint64_t approach_start = r.u64();
    const std::uint64_t count = r.u64();
    if (count == 0 || approach_start >= count || count > payload.size() / 48) {
      why = "bad waypoint count";
      return std::nullopt;
    }
    result.trajectory = decode_trajectory(r, approach_start, count, request, why);
    if (!result.trajectory) return std::nullopt;
  }
  if (r.failed() || !r.at_end()) {
    why = "malformed contents";
    return std::nullopt;
  }
  return result;
}

std::optional<std::filesystem::path> env_path(const char* name, const char* suffix) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::filesystem::path(value) / suffix;
}

void warn(const std::filesystem::path& file, std::string_view what) {
  std::cerr << "telos: warning: plan cache file " << file.string() << ": " << what
            << " (ignored; it is planned again and replaced)\n";
}

}  // namespace

PlanStore::PlanStore(std::filesystem::path directory) : directory_(std::move(directory)) {}

std::optional<std::filesystem::path> PlanStore::environment_directory() {
  if (const char* value = std::getenv("TELOS_PLAN_CACHE"); value != nullptr && *value != '\0') {
    if (std::string_view(value) == "off") return std::nullopt;
    return std::filesystem::path(value);
  }
  if (auto xdg = env_path("XDG_CACHE_HOME", "telos/plans")) return xdg;
  return env_path("HOME", ".cache/telos/plans");
}

void PlanStore::disable_for_process() { ::setenv("TELOS_PLAN_CACHE", "off", 1); }

std::shared_ptr<const PlanStore> PlanStore::from_environment() {
  auto directory = environment_directory();
  if (!directory) return nullptr;
  return std::make_shared<const PlanStore>(std::move(*directory));
}

std::filesystem::path PlanStore::path(const PlanKey& key) const {
  char name[64];
  std::snprintf(name, sizeof name, "%016llx-%016llx.plan",
                static_cast<unsigned long long>(key.scene),
                static_cast<unsigned long long>(key.request));
  return directory_ / name;
}

std::optional<PlanResult> PlanStore::load(const PlanKey& key, const PlanRequest& request) const {
  const auto file = path(key);
  std::string buffer;
  if (!read_whole_file(file, buffer)) return std::nullopt;  // a miss
  const std::string_view bytes = buffer;
  Reader r(bytes);
  if (r.raw(kMagic.size()) != kMagic) {
    warn(file, "not a plan file");
    return std::nullopt;
  }
  // An older format is an older build's file: stale, like any other build's.
  if (r.u64() != kFormat) return std::nullopt;
  const std::uint64_t version = r.u64();
  const std::uint64_t scene = r.u64();
  const std::uint64_t digest = r.u64();
  const std::uint64_t size = r.u64();
  const std::string_view payload = r.raw(size);
  const std::uint64_t sum = r.u64();
  if (r.failed() || !r.at_end()) {
    warn(file, "truncated");
    return std::nullopt;
  }
  if (sum != checksum(bytes.substr(0, bytes.size() - 8))) {
    warn(file, "checksum mismatch");
    return std::nullopt;
  }
  // Another build's or another key's file under this name is stale, never used.
  if (version != build_identity() || scene != key.scene || digest != key.request) {
    return std::nullopt;
  }
  std::string why;
  auto result = decode_payload(payload, request, why);
  if (!result) warn(file, why);
  return result;
}

void PlanStore::save(const PlanKey& key, const PlanResult& result) const {
  Writer w;
  w.raw(kMagic);
  w.u64(kFormat);
  w.u64(build_identity());
  w.u64(key.scene);
  w.u64(key.request);
  const std::string payload = encode_payload(result);
  w.u64(payload.size());
  w.raw(payload);
  std::string bytes = w.bytes();
  const std::uint64_t sum = checksum(bytes);
  Writer tail;
  tail.u64(sum);
  bytes += tail.bytes();

  static std::atomic<std::uint64_t> counter{0};
  const auto file = path(key);
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  std::ostringstream tmp_name;
  tmp_name << file.filename().string() << ".tmp." << ::getpid() << '.' << counter++;
  const auto tmp = directory_ / tmp_name.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      std::cerr << "telos: warning: cannot write the plan cache file " << tmp.string() << "\n";
      return;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    std::cerr << "telos: warning: cannot write the plan cache file " << file.string() << "\n";
  }
}

}  // namespace telos::planners
