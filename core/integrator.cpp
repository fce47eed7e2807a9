#include "core/integrator.h"
#include "core/parallel.h"

namespace fiberdem {

void kick(ElementStore& s, double h) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i)
    kick_element(s, i, h);
}

void drift(ElementStore& s, double dt) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i)
    drift_element(s, i, dt);
}

void add_body_forces(ElementStore& s, const Vec3& gravity, double gamma) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i)
    add_body_forces_element(s, i, gravity, gamma);
}

void hold_fixed(ElementStore& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.fixed[i]) continue;
    s.velocity[i].setZero();
    s.angular_velocity[i].setZero();
  }
}

}  // namespace fiberdem
