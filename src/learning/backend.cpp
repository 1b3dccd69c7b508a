#include "learning/backend.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#ifndef DI_LEARNING_BACKEND
#define DI_LEARNING_BACKEND "libdi_learning_torch.so"
#endif

namespace di::learning::backend {

const Backend& get() {
  static const Backend* loaded = [] {
    const char* env = std::getenv("DI_LEARNING_BACKEND");
    const std::string path = env != nullptr && *env != '\0' ? env : DI_LEARNING_BACKEND;
    // Kept loaded for the life of the process: libtorch does not support being unloaded.
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (module == nullptr)
      throw std::runtime_error("cannot load the learning backend " + path + ": " + ::dlerror());
    void* entry = ::dlsym(module, "di_learning_backend_v2");
    if (entry == nullptr)
      throw std::runtime_error("the learning backend " + path +
                               " has no entry point di_learning_backend_v2");
    return reinterpret_cast<decltype(&di_learning_backend_v2)>(entry)();
  }();
  return *loaded;
}

}  // namespace di::learning::backend
