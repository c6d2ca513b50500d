#include <kessel/threed/navier_stokes.h>
#include <kessel/threed/section_probe.h>

#include <cmath>

namespace kessel::threed
{
  double
  section_mean_pressure(const NavierStokes         &solver,
                        const dealii::Point<3>     &centre,
                        const dealii::Tensor<1, 3> &normal,
                        const double                radius,
                        const unsigned int          n_radial,
                        const unsigned int          n_angular)
  {
    // An orthonormal pair (e1, e2) spanning the section.
    const dealii::Tensor<1, 3> n = normal / normal.norm();
    dealii::Tensor<1, 3>       helper;
    helper[std::abs(n[0]) < 0.9 ? 0 : 1] = 1.;
    dealii::Tensor<1, 3> e1              = helper - (helper * n) * n;
    e1 /= e1.norm();
    const dealii::Tensor<1, 3> e2 = dealii::cross_product_3d(n, e1);

    std::vector<dealii::Point<3>> points;
    std::vector<double>           weights;
    for (unsigned int i = 0; i < n_radial; ++i)
      for (unsigned int j = 0; j < n_angular; ++j)
        {
          const double r = (i + 0.5) / n_radial * radius;
          const double t = 2. * M_PI * j / n_angular;
          points.push_back(centre + r * std::cos(t) * e1 +
                           r * std::sin(t) * e2);
          weights.push_back(r);
        }
    const auto values = solver.evaluate(points);
    double     sum = 0., total = 0.;
    for (unsigned int k = 0; k < points.size(); ++k)
      {
        sum += weights[k] * values[k][3];
        total += weights[k];
      }
    return sum / total;
  }
} // namespace kessel::threed
