#include "learning/backend.h"

#include <dlfcn.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#ifndef DI_LEARNING_BACKEND
#define DI_LEARNING_BACKEND "libdi_learning_torch.so"
#endif
// Where `cmake --install` puts the module under the prefix configured at build time: the module is
// $DI_LEARNING_BACKEND, else the build's while it is there, else the installed one.
#ifndef DI_INSTALLED_LEARNING_BACKEND
#define DI_INSTALLED_LEARNING_BACKEND DI_LEARNING_BACKEND
#endif

namespace di::learning::backend {

namespace {

const Backend* load_module() {
  const char* env = std::getenv("DI_LEARNING_BACKEND");
  // The build's module while it is there, else the installed one.
  const std::string path = env != nullptr && *env != '\0' ? env
                           : std::filesystem::exists(DI_LEARNING_BACKEND)
                               ? DI_LEARNING_BACKEND
                               : DI_INSTALLED_LEARNING_BACKEND;
  // Kept loaded for the life of the process: libtorch does not support being unloaded.
  void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr)
    throw std::runtime_error("cannot load the learning backend " + path + ": " + ::dlerror());
  void* entry = ::dlsym(module, "di_learning_backend_v2");
  if (entry == nullptr)
    throw std::runtime_error("the learning backend " + path +
                             " has no entry point di_learning_backend_v2");
  return reinterpret_cast<decltype(&di_learning_backend_v2)>(entry)();
}

// The one load of the module, on whichever thread asks first (preload's, or get()'s).
struct Loader {
  std::mutex mutex;
  std::condition_variable loaded;
  bool started = false;
  bool done = false;
  const Backend* backend = nullptr;
  std::exception_ptr error;

  void load() {
    const Backend* b = nullptr;
    std::exception_ptr e;
    try {
      b = load_module();
    } catch (...) {
      e = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    backend = b;
    error = e;
    done = true;
    loaded.notify_all();
  }
};

Loader& loader() {
  static Loader l;
  return l;
}

}  // namespace

void preload() {
  Loader& l = loader();
  {
    const std::lock_guard lock(l.mutex);
    if (l.started)
      return;
    l.started = true;
  }
  std::thread([&l] { l.load(); }).detach();
}

bool wait_until_loaded(const Deadline& deadline) {
  preload();
  Loader& l = loader();
  std::unique_lock lock(l.mutex);
  while (!l.done) {
    if (deadline.expired())
      return false;
    l.loaded.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

bool loading() {
  Loader& l = loader();
  const std::lock_guard lock(l.mutex);
  return l.started && !l.done;
}

const Backend& get() {
  Loader& l = loader();
  std::unique_lock lock(l.mutex);
  if (!l.started) {
    l.started = true;
    lock.unlock();
    l.load();
    lock.lock();
  }
  l.loaded.wait(lock, [&] { return l.done; });
  if (l.error)
    std::rethrow_exception(l.error);
  return *l.backend;
}

}  // namespace di::learning::backend
