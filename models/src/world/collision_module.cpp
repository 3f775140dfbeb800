#include "telos/models/world/collision_module.hpp"

#include <atomic>
#include <future>
#include <mutex>
#include <string>
#include <system_error>

#include "telos/core/input_error.hpp"
#include "telos/core/shared_module.hpp"

#ifndef TELOS_COLLISION_MODULE_RELATIVE_DIR
#error "TELOS_COLLISION_MODULE_RELATIVE_DIR must be defined by the build"
#endif
#ifndef TELOS_COLLISION_MODULE_INSTALL_PATH
#error "TELOS_COLLISION_MODULE_INSTALL_PATH must be defined by the build"
#endif
#ifndef TELOS_COLLISION_MODULE_BUILD_PATH
#error "TELOS_COLLISION_MODULE_BUILD_PATH must be defined by the build"
#endif

namespace telos::models {

namespace {

SharedModuleSpec spec() {
  SharedModuleSpec s;
  s.what = "collision module";
  s.environment = "TELOS_COLLISION_MODULE";
  s.file_name = CollisionModule::kFileName;
  s.entry_point = kCollisionModuleEntryPoint;
  s.relative_dir = TELOS_COLLISION_MODULE_RELATIVE_DIR;
  s.install_path = TELOS_COLLISION_MODULE_INSTALL_PATH;
  s.build_path = TELOS_COLLISION_MODULE_BUILD_PATH;
  return s;
}

// What loading gave: the narrowphase, or why there is none.
struct Loaded {
  const CollisionNarrowphase* narrowphase = nullptr;
  std::string error;
};

// The process's one load. Never destroyed: a load still running on its thread when the program
// ends must find it alive.
struct Loading {
  std::once_flag started;
  std::shared_future<Loaded> result;
  std::atomic<const CollisionNarrowphase*> ready{nullptr};
};

Loading& loading() {
  static auto* l = new Loading;
  return *l;
}

Loaded load() {
  Loaded out;
  const SharedModuleEntry e = open_shared_module(spec());
  if (e.entry == nullptr) {
    out.error = e.error;
    return out;
  }
  out.narrowphase = reinterpret_cast<CollisionModuleEntryPoint>(e.entry)();
  if (out.narrowphase == nullptr)
    out.error = "collision module: " + e.path.string() + " gave no narrowphase";
  loading().ready.store(out.narrowphase, std::memory_order_release);
  return out;
}

void start() {
  Loading& l = loading();
  std::call_once(l.started, [&l] {
    try {
      l.result = std::async(std::launch::async, load).share();
    } catch (const std::system_error&) {
      // No thread to spare (a process limit): the first exact answer loads it instead.
      l.result = std::async(std::launch::deferred, load).share();
    }
  });
}

}  // namespace

std::vector<std::filesystem::path> CollisionModule::candidates() {
  return shared_module_candidates(spec());
}

std::optional<std::filesystem::path> CollisionModule::locate() {
  return locate_shared_module(spec());
}

void CollisionModule::preload() { start(); }

bool CollisionModule::loaded() { return ready() != nullptr; }

const CollisionNarrowphase* CollisionModule::ready() {
  return loading().ready.load(std::memory_order_acquire);
}

const CollisionNarrowphase& CollisionModule::narrowphase() {
  if (const CollisionNarrowphase* n = ready()) return *n;
  start();
  // A copy per caller: threads share the state safely only through their own futures.
  const std::shared_future<Loaded> result = loading().result;
  const Loaded& l = result.get();
  if (l.narrowphase == nullptr) throw InputError(l.error);
  return *l.narrowphase;
}

}  // namespace telos::models
