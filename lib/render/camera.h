#pragma once
// Primary rays: a pinhole, or a thin lens focused at focus_distance.

#include <Eigen/Core>

#include "render/scene.h"

namespace cf::render {

class Camera {
 public:
  /// desc: placement (eye already resolved for auto-framing); width, height: full image, pixels.
  Camera(const CameraDesc& desc, int width, int height);

  /// The ray through film position (x, y) in pixels (y down, (0,0) the
  /// top-left corner of the image), lens sample u in [0,1)².
  /// Inline: one call per camera sample; a thin lens goes on out of line.
  void ray(double x, double y, const Eigen::Vector2d& u, Eigen::Vector3d& origin,
           Eigen::Vector3d& direction) const {
    const Eigen::Vector3d d = film_direction(x, y);
    if (m_lens_radius <= 0) {
      origin = m_eye;
      direction = d.normalized();
      return;
    }
    lens_ray(d, u, origin, direction);
  }
  /// A pinhole's ray() by value (has_lens() false): from eye(), along this
  /// unit direction; the same bits. Returned, not written through
  /// references, its numbers stay in registers (a thin lens's out-of-line
  /// call kept them on the stack).
  Eigen::Vector3d pinhole_direction(double x, double y) const { return film_direction(x, y).normalized(); }
  const Eigen::Vector3d& eye() const { return m_eye; }
  /// Where the pinhole's ray towards point p crosses the film, in pixels (as
  /// ray() takes x, y); false when p is not in front of the eye.
  bool film_position(const Eigen::Vector3d& p, double& x, double& y) const {
    const Eigen::Vector3d q = p - m_eye;
    const double depth = q.dot(m_forward);
    if (!(depth > 0)) return false;
    x = (q.dot(m_right) / depth + m_tan_half * m_aspect) / m_sx;
    y = (m_tan_half - q.dot(m_up) / depth) / m_sy;
    return true;
  }
  /// Whether ray() uses its lens sample (a thin lens, not a pinhole).
  bool has_lens() const { return m_lens_radius > 0; }
  /// Unit viewing direction (for camera-space depth).
  const Eigen::Vector3d& forward() const { return m_forward; }

 private:
  // The pinhole's direction through film position (x, y), at unit forward
  // distance (precomputed scales: no division per ray).
  Eigen::Vector3d film_direction(double x, double y) const {
    const double sx = x * m_sx - m_tan_half * m_aspect;
    const double sy = m_tan_half - y * m_sy;
    return m_forward + sx * m_right + sy * m_up;
  }
  // ray() through a thin lens, for d the pinhole's direction at unit forward distance.
  void lens_ray(const Eigen::Vector3d& d, const Eigen::Vector2d& u, Eigen::Vector3d& origin,
                Eigen::Vector3d& direction) const;
  Eigen::Vector3d m_eye, m_forward, m_right, m_up;
  double m_tan_half, m_aspect, m_lens_radius, m_focus;
  double m_sx, m_sy;  // film offset per pixel at unit forward distance
  int m_width, m_height;
};

}  // namespace cf::render
