#pragma once
// The paper BSDF of Papas, de Mesa and Jensen 2014 ("A Physically-Based BSDF
// for Modeling the Appearance of Paper"): a thin slab of fibres between two
// rough dielectric faces, seen from either side (z > 0 is the front face,
// z < 0 the back); six lobes (GGX reflection per face, single scattering and
// diffusion in reflection and transmission). How each is built, and its
// energy bookkeeping: paper_bsdf.cpp. Indices below 1 are taken as 1,
// roughness is clamped to [1e-3, 1]. Units: only optical depths
// σ · thickness enter (σ per mm with thickness in mm assumed).

#include "render/bsdf.h"

#include <array>
#include <cstdint>
#include <vector>

namespace cf::render {

namespace detail {
struct PaperTable;  // per-material single-scattering tables (paper_table.h)
struct MuCell {     // a cosine's cell in the tables' μ axis, and where in it
  int m = 0;
  double f = 0;
};
}  // namespace detail

/// Material parameters of a sheet of paper. Defaults from the Atrc renderer's
/// paper material (DESIGN.md "Rendering"). σ and thickness are in reciprocal
/// units of each other (σ per mm with thickness in mm, assumed); only the
/// optical depths thickness·σ enter the model.
struct PaperParams {         // defaults from the Atrc renderer's paper material (DESIGN.md)
  double thickness = 0.262;  // slab thickness in the unit σ is per (mm, with σ in mm⁻¹)
  double sigma_s = 81.38;    // scattering coefficient
  double sigma_a = 0.001;    // absorption coefficient
  double g_forward = 0.335, g_backward = -0.841, forward_weight = 0.997;  // two-lobe HG phase
  double ior_front = 1.29, ior_back = 1.55;
  double roughness_front = 0.419, roughness_back = 0.892;
  Color tint_front = Color::Ones(),
        tint_back = Color::Ones();  // colour texture multipliers (albedo of the fibres seen from each side)
};

/// The paper BSDF at one hit point. Built per hit (textures vary thickness and
/// tint): construction is cheap (closed-form multipole totals, a lookup of the
/// material's shared single-scattering table; the first BSDF of a material
/// builds that table, ~0.1-0.3 s).
class PaperBsdf final : public Bsdf {
 public:
  /// Lobes, in the order sample() chooses among them.
  enum Lobe : int {
    kSpecularFront = 0,  ///< GGX reflection off the front face (wo, wi both z > 0)
    kSpecularBack,       ///< GGX reflection off the back face (both z < 0)
    kSingleReflect,      ///< single scattering, same side
    kSingleTransmit,     ///< single scattering, through the sheet
    kDiffuseReflect,     ///< multiple scattering, same side (diffuse, shaped by the face)
    kDiffuseTransmit,    ///< multiple scattering and unscattered light, through the sheet (diffuse)
    kLobeCount
  };

  explicit PaperBsdf(const PaperParams& params);

  Color eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override;
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override;
  Color eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const override;
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, double u_lobe,
                                   const Eigen::Vector2d& u) const override;
  Color albedo(const Eigen::Vector3d& wo) const override;

  /// f of one lobe alone (for tests and debugging); eval() is the sum over lobes.
  Color eval_lobe(Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const;
  /// Density of sampling wi with one lobe's own strategy (given that lobe).
  double pdf_lobe(Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const;
  /// Samples wi from one lobe's own strategy; empty when it fails.
  std::optional<Eigen::Vector3d> sample_lobe(Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const;
  /// Probabilities with which sample(wo, ·) picks each lobe (sum 1, or all 0).
  std::array<double, kLobeCount> lobe_probabilities(const Eigen::Vector3d& wo) const;
  /// Directional albedo ∫ f_lobe |cos θi| dωi of each lobe at wo, untinted, from
  /// the tables (what sampling and albedo() use; tests check it against quadrature).
  std::array<double, kLobeCount> lobe_albedos(const Eigen::Vector3d& wo) const;

  /// Multipole totals for light entering the front face (before the boundary
  /// transmittance and tint), for tests.
  double diffuse_reflectance() const { return m_Rd; }
  double diffuse_transmittance() const { return m_Td; }

 private:
  // sample_lobe(), inline in sample().
  std::optional<Eigen::Vector3d> lobe_direction(Lobe lobe, const Eigen::Vector3d& wo,
                                                const Eigen::Vector2d& u) const;
  // Bilinear lookup in a [τ][μ] table at this BSDF's τ.
  double table_value(const std::vector<double>& values, double mu) const;
  double table_value(const std::vector<double>& values, detail::MuCell c) const;
  // pdf() for lobe probabilities already computed for wo.
  double mixture_pdf(const std::array<double, kLobeCount>& prob, const Eigen::Vector3d& wo,
                     const Eigen::Vector3d& wi) const;
  // What depends on wo alone: the lobe albedos and probabilities, and wo's
  // table cell with the lookups eval_pdf() needs there (zero when wo.z() == 0).
  struct WoTerms {
    std::array<double, kLobeCount> albedos{};  // lobe_albedos(wo)
    std::array<double, kLobeCount> prob{};     // lobe_probabilities(wo)
    detail::MuCell cell;                       // of |wo.z()|
    double t = 0, k = 0, u = 0;                // transmittance, multiple_in, u_in on wo's side there
  };
  // The terms at wo, remembered per thread for the last (BSDF, wo): the path
  // tracer asks at one wo for the albedo, the light sample's value and
  // density, and a BSDF sample. Valid until the thread's next call.
  const WoTerms& wo_terms(const Eigen::Vector3d& wo) const;
  WoTerms compute_wo_terms(const Eigen::Vector3d& wo) const;
  // eval(), and with pdf also mixture_pdf() into *pdf, from the terms at wo
  // (wo_terms(wo)), sharing the lookups at wi and the GGX terms.
  Color eval_pdf(const WoTerms& at_wo, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double* pdf) const;
  // K(μ): the part of light entering side `side` at cosine mu that scatters
  // more than once (feeds the diffusion lobes, also their exit distribution).
  double multiple_in(int side, double mu) const;
  double multiple_in(int side, detail::MuCell c) const;

  PaperParams m_p;
  const detail::PaperTable* m_table = nullptr;  // shared, lives as long as the process
  double m_tau = 0;                             // optical thickness σt · thickness
  int m_tau_index = 0;                          // table cell of m_tau
  double m_tau_frac = 0;
  double m_Rd = 0, m_Td = 0;              // multipole totals, front-lit
  double m_k[2] = {0, 0}, m_k_max = 0;    // exit normalisations 2∫K μ dμ per side
  double m_ms_r[2] = {0, 0}, m_ms_t = 0;  // multiple-scattering lobe scales
  double m_u[2] = {0, 0}, m_u_max = 0;    // exit normalisations of unscattered light
  Color m_tint_t = Color::Ones();         // sqrt(tint_front tint_back)
  std::uint64_t m_id = 0;                 // unique per construction (keys the per-thread memo)
};

}  // namespace cf::render
