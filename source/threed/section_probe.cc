#include <kessel/threed/navier_stokes.h>
#include <kessel/threed/section_probe.h>

#include <cmath>

namespace kessel::threed
{
  namespace
  {
    /// Polar midpoint-rule points and area weights (cm^2) of a disc.
    void
    disc_points(const dealii::Point<3>        &centre,
                const dealii::Tensor<1, 3>    &n,
                const double                   radius,
                const unsigned int             n_radial,
                const unsigned int             n_angular,
                std::vector<dealii::Point<3>> &points,
                std::vector<double>           &weights)
    {
      // An orthonormal pair (e1, e2) spanning the section.
      dealii::Tensor<1, 3> helper;
      helper[std::abs(n[0]) < 0.9 ? 0 : 1] = 1.;
      dealii::Tensor<1, 3> e1              = helper - (helper * n) * n;
      e1 /= e1.norm();
      const dealii::Tensor<1, 3> e2 = dealii::cross_product_3d(n, e1);
      const double               dr = radius / n_radial;
      const double               dt = 2. * M_PI / n_angular;
      for (unsigned int i = 0; i < n_radial; ++i)
        for (unsigned int j = 0; j < n_angular; ++j)
          {
            const double r = (i + 0.5) * dr;
            const double t = j * dt;
            points.push_back(centre + r * std::cos(t) * e1 +
                             r * std::sin(t) * e2);
            weights.push_back(r * dr * dt);
          }
    }
  } // namespace



  std::vector<double>
  section_fluxes(const NavierStokes      &solver,
                 const std::vector<Disc> &discs,
                 const unsigned int       n_radial,
                 const unsigned int       n_angular)
  {
    std::vector<dealii::Point<3>> points;
    std::vector<double>           weights;
    for (const auto &disc : discs)
      disc_points(disc.centre,
                  disc.normal / disc.normal.norm(),
                  disc.radius,
                  n_radial,
                  n_angular,
                  points,
                  weights);
    const auto          values = solver.evaluate(points);
    std::vector<double> fluxes(discs.size(), 0.);
    for (unsigned int k = 0; k < points.size(); ++k)
      {
        const auto &disc = discs[k / (n_radial * n_angular)];
        const auto  n    = disc.normal / disc.normal.norm();
        for (unsigned int c = 0; c < 3; ++c)
          fluxes[k / (n_radial * n_angular)] +=
            weights[k] * values[k][c] * n[c];
      }
    return fluxes;
  }



  double
  section_flux(const NavierStokes         &solver,
               const dealii::Point<3>     &centre,
               const dealii::Tensor<1, 3> &normal,
               const double                radius,
               const unsigned int          n_radial,
               const unsigned int          n_angular)
  {
    return section_fluxes(solver,
                          {{centre, normal, radius}},
                          n_radial,
                          n_angular)[0];
  }



  double
  section_mean_pressure(const NavierStokes         &solver,
                        const dealii::Point<3>     &centre,
                        const dealii::Tensor<1, 3> &normal,
                        const double                radius,
                        const unsigned int          n_radial,
                        const unsigned int          n_angular)
  {
    std::vector<dealii::Point<3>> points;
    std::vector<double>           weights;
    disc_points(centre,
                normal / normal.norm(),
                radius,
                n_radial,
                n_angular,
                points,
                weights);
    std::vector<bool> inside;
    const auto        values = solver.evaluate(points, &inside);
    double            sum = 0., total = 0.;
    for (unsigned int k = 0; k < points.size(); ++k)
      if (inside[k])
        {
          sum += weights[k] * values[k][3];
          total += weights[k];
        }
    return sum / total;
  }
} // namespace kessel::threed
