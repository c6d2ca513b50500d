#ifndef KESSEL_THREED_INFLOW_H
#define KESSEL_THREED_INFLOW_H

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <kessel/base/time_series.h>
#include <kessel/network/volume_mesh.h>

#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace kessel::threed
{
  /**
   * The inlet flow Q(t) (cm^3/s, outward-normal convention: inflow is
   * negative): the table interpolated linearly, or its Fourier series
   * truncated after @p n_modes harmonics (the form Womersley profiles need).
   * The Fourier modes B_n, Q(t) = Re sum_n B_n e^{i n omega t}, are computed
   * from the linear interpolant sampled at 1024 points per period.
   */
  class FlowWaveform
  {
  public:
    FlowWaveform(const base::TimeSeries &flow,
                 bool                    fourier,
                 unsigned int            n_modes);

    double
    value(double t) const;

    /// B_0 (the mean) ... B_N; only B_0 for a constant flow.
    const std::vector<std::complex<double>> &
    modes() const;

    /// Angular frequency 2 pi / T (1/s); 0 for a constant flow.
    double
    omega() const;

  private:
    base::TimeSeries                  table;
    bool                              fourier;
    std::vector<std::complex<double>> coefficients;
  };



  /// How the inflow velocity is distributed over the inlet cap.
  enum class ProfileType
  {
    parabolic,
    plug,
    womersley
  };

  ProfileType
  profile_type_from_name(const std::string &name);

  /**
   * The inlet velocity u(x, t) = n sum_n Re(B_n e^{i n omega t} s_n(x)) on a
   * cap of any shape, n the cap's mean outward normal. The shapes s_n are
   * computed on the discrete cap (P1 on its triangles, quadrilaterals split
   * in two) and scaled to unit flux, so the discrete flux of the profile is
   * Q(t) exactly:
   * - parabolic: -lap phi = 1 on the cap, phi = 0 on its rim (the
   *   Poiseuille parabola on a circle), for every mode;
   * - plug: 1 inside, 0 on the rim;
   * - womersley: for harmonic n, (i n omega rho - mu lap) phi_n = 1, phi_n
   *   = 0 on the rim — on a circle exactly Womersley's Bessel-function
   *   profile, here for any cap shape.
   * The profile is evaluated at cap vertices (the P1/Q1 support points);
   * anywhere else it throws.
   */
  class InflowProfile : public dealii::Function<3>
  {
  public:
    /// @p mesh is the whole (serial) mesh, @p face_id the inlet cap;
    /// @p n_components of the solution (velocity first).
    InflowProfile(const network::VolumeMesh &mesh,
                  unsigned int               face_id,
                  ProfileType                type,
                  const FlowWaveform        &flow,
                  double                     density,
                  double                     viscosity,
                  unsigned int               n_components = 4);
    ~InflowProfile() override;

    /// Orients the profile by the outward normal the solver measured.
    void
    set_outward_normal(const dealii::Tensor<1, 3> &outward);

    double
    value(const dealii::Point<3> &p,
          const unsigned int      component = 0) const override;

    /// Q(t) (cm^3/s, outward normal) that the profile carries at time t.
    double
    flow(double t) const;

    /// Mean unit normal of the cap (outward after set_outward_normal).
    const dealii::Tensor<1, 3> &
    normal() const;

    /// Area of the discrete cap (cm^2).
    double
    area() const;

  private:
    struct Index;
    std::unique_ptr<Index>        index;
    std::vector<dealii::Point<3>> vertices;
    /// shapes[n][v]: unit-flux shape of mode n at cap vertex v (1/cm^2).
    std::vector<std::vector<std::complex<double>>> shapes;
    ProfileType                                    type;
    FlowWaveform                                   waveform;
    dealii::Tensor<1, 3>                           mean_normal;
    double                                         cap_area  = 0.;
    double                                         tolerance = 0.;
  };
} // namespace kessel::threed

#endif
