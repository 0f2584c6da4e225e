#include "render/camera.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "render/sampling.h"

namespace cf::render {

Camera::Camera(const CameraDesc& d, int width, int height) : m_eye(d.eye), m_width(width), m_height(height) {
  m_forward = (d.target - d.eye).normalized();
  m_right = m_forward.cross(d.up).normalized();
  m_up = m_right.cross(m_forward);
  m_tan_half = std::tan(d.fov_deg * std::numbers::pi / 360);
  m_aspect = static_cast<double>(width) / height;
  m_lens_radius = d.aperture / 2;
  m_focus = d.focus_distance > 0 ? d.focus_distance : (d.target - d.eye).norm();
  m_sx = 2 * m_tan_half * m_aspect / width;
  m_sy = 2 * m_tan_half / height;
}

void Camera::lens_ray(const Eigen::Vector3d& d, const Eigen::Vector2d& u, Eigen::Vector3d& origin,
                      Eigen::Vector3d& direction) const {
  // The point at the focus plane stays sharp; the origin moves on the lens.
  const Eigen::Vector3d focus = m_eye + d * m_focus;
  const Eigen::Vector2d disk = square_to_disk_concentric(u) * m_lens_radius;
  origin = m_eye + disk.x() * m_right + disk.y() * m_up;
  direction = (focus - origin).normalized();
}

}  // namespace cf::render
