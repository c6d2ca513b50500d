// Backflow stabilisation (traction + beta rho (u.n)_- u on outlets): in
// steady Poiseuille flow entering the cylinder through its outlet (the
// inlet cap carries the parabolic profile of the outgoing flow), the term
// adds the normal traction -beta rho (u.n)^2, so the outlet cap's mean
// pressure drops by beta rho <(u.n)^2> = beta rho (4/3) (Q/A)^2 for the
// parabola, linearly in beta; when the flow leaves through the outlet the
// term must vanish and the solution not change at all.

#include "threed_test.h"

namespace
{
  /// Steady outlet cap pressure for inflow @p q (cm^3/s into the model
  /// through `inlet`) and backflow coefficient @p beta.
  double
  outlet_pressure(const double q, const double beta)
  {
    std::ostringstream prm;
    prm << "set Model = navier-stokes\n"
        << "subsection Built-in model\n set Radius = 0.5\n set Length = 4\n"
        << "end\nsubsection Navier-Stokes\n set Time step = 1\n"
        << " set rho_infinity = 0\n set Backflow stabilization = " << beta
        << "\n set Outlet conditions = outlet: RESISTANCE 100\n"
        << " subsection Mesh\n  set Source = hex-cylinder\n"
        << "  set Hex refinements = 2\n end\n"
        << " subsection Inflow\n  set Steady flow = " << q << "\n end\n"
        << " subsection Nonlinear solver\n  set Tangent = every iteration\n"
        << "  set Relative residual tolerance = 1e-10\n"
        << "  set Absolute residual tolerance = 1e-12\n"
        << "  set Increment tolerance = 1e-10\n end\n"
        << " subsection Linear solver\n  set Tolerance = 1e-10\n end\nend\n";
    const auto    run = parse_run(prm.str());
    std::ofstream sink;
    auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
    double        p          = 0.;
    for (unsigned int step = 0; step < 30; ++step)
      {
        const auto report = simulation->solver->advance();
        AssertThrow(report.converged, dealii::ExcMessage(report.failure));
        const double next = simulation->solver->cap_pressures()[1];
        if (std::abs(next - p) < 1e-9 * std::abs(next))
          break;
        p = next;
      }
    return p;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double rho = 1.06, q = 5., area = M_PI * 0.25;
  const double mean_square = 4. / 3. * std::pow(q / area, 2);
  std::cout << std::fixed << std::setprecision(4);

  const double p0 = outlet_pressure(-q, 0.);
  for (const double beta : {0.2, 0.4})
    {
      const double shift    = outlet_pressure(-q, beta) - p0;
      const double expected = -beta * rho * mean_square;
      std::cout << "reversed flow, beta " << beta << ": outlet pressure shift "
                << shift << " dyn/cm^2, beta rho "
                << "<(u.n)^2> predicts " << expected << ", within 5 %: "
                << (std::abs(shift / expected - 1.) < 0.05 ? "yes" : "NO")
                << '\n';
    }
  const double forward = outlet_pressure(q, 0.2) - outlet_pressure(q, 0.);
  std::cout << "outflow: beta changes nothing (below 1e-9 relative): "
            << (std::abs(forward) < 1e-9 * 500. ? "yes" : "NO") << '\n';
}
