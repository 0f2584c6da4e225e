#pragma once
// Single scattering in the paper slab (Hanrahan & Krueger 1993 with
// refraction at the faces), per unit solid angle of the exit direction, and
// the side conventions the paper BSDF's pieces share. Internal to lib/render.

#include <Eigen/Core>

namespace cf::render::detail {

/// Everything the single-scattering lobes depend on besides the thickness.
struct Optics {
  double albedo;                            ///< single-scattering albedo σs / σt
  double g_forward, g_backward, w_forward;  ///< two-lobe Henyey-Greenstein phase
  double eta[2], alpha[2];                  ///< per face (0 front, 1 back): index, GGX width
  bool operator==(const Optics&) const = default;
};

/// Side 0 is the front (z > 0), side 1 the back.
inline int side_of(const Eigen::Vector3d& w) { return w.z() > 0 ? 0 : 1; }
/// w in the frame of face `side`, whose normal is +z there.
inline Eigen::Vector3d to_face(const Eigen::Vector3d& w, int side) {
  return side == 0 ? w : Eigen::Vector3d(w.x(), w.y(), -w.z());
}

/// f of single scattering back out of the face it entered, optical thickness
/// tau; wo, wi in the face frame (z > 0); to, ti the boundary transmittances.
double single_reflection(const Optics& o, int side, double tau, const Eigen::Vector3d& wo,
                         const Eigen::Vector3d& wi, double to, double ti);
/// f of single scattering through the sheet, wo and wi on opposite sides (global frame).
double single_transmission(const Optics& o, double tau, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi,
                           double to, double ti);

}  // namespace cf::render::detail
