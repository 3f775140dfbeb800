#include "telos/planners/plan_store.hpp"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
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
constexpr std::uint64_t kFormat = 1;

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

std::uint64_t checksum(std::string_view bytes) {
  std::uint64_t h = 0x51ed27c9a3f4b680ULL;
  for (const char c : bytes) h = mix64(h ^ static_cast<unsigned char>(c));
  return mix64(h ^ bytes.size());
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
    for (int i = 0; i < q.size(); ++i) q[i] = f64();
    return q;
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
  }
  return w.bytes();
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
    std::vector<Joints> waypoints(count);
    for (auto& q : waypoints) q = r.joints();
    if (r.failed()) {
      why = "truncated or non-finite waypoints";
      return std::nullopt;
    }
    result.trajectory = std::make_shared<const ReferenceTrajectory>(std::move(waypoints),
                                                                    request.timing, approach_start);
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
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;  // a miss
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(bytes);
  if (r.raw(kMagic.size()) != kMagic || r.u64() != kFormat) {
    warn(file, "not a plan file of this format");
    return std::nullopt;
  }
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
