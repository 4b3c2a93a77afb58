#include "cganrrt/core/plugin.hpp"
#include "cganrrt/gan/backend.hpp"

namespace cganrrt::gan {

namespace {
// Any object of this library: the plugin is looked for beside the file holding it.
const int kAnchor = 0;
using BackendFunction = const Backend* (*)();
}  // namespace

const Backend& torch_backend() {
  static const Backend* const backend = [] {
#ifdef CGANRRT_WITH_TORCH
    const char* fix = "the models need it: reinstall cganrrt, or check LibTorch's libraries";
#else
    const char* fix =
        "this cganrrt was built without LibTorch (-DCGANRRT_WITH_TORCH=OFF), and the models need "
        "it";
#endif
    return reinterpret_cast<BackendFunction>(
        core::plugin_symbol(&kAnchor, "cganrrt_gan_backend", "cganrrt_gan_backend_v1", fix))();
  }();
  return *backend;
}

}  // namespace cganrrt::gan
