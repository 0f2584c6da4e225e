#include "primo/serial_openmp.h"

#include <dlfcn.h>

namespace cf::primo {
namespace {

// The OpenMP runtime CHOLMOD was linked with, looked up at run time: curvefold
// itself is built without OpenMP (Eigen would parallelise its dense products).
struct OpenMpRuntime {
  int (*get_levels)() = nullptr;
  void (*set_levels)(int) = nullptr;
  OpenMpRuntime() {
    get_levels = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
    set_levels = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
    if (!get_levels || !set_levels) get_levels = nullptr, set_levels = nullptr;
  }
};

const OpenMpRuntime& runtime() {
  static const OpenMpRuntime r;
  return r;
}

}  // namespace

// No active parallel level: every region gets a team of one.
SerialOpenMp::SerialOpenMp() {
  const OpenMpRuntime& r = runtime();
  if (!r.set_levels) return;
  m_previous = r.get_levels();
  r.set_levels(0);
}

SerialOpenMp::~SerialOpenMp() {
  if (m_previous >= 0) runtime().set_levels(m_previous);
}

}  // namespace cf::primo
