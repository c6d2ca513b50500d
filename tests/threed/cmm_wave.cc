// A pressure wave in a straight membrane tube (coupled momentum method):
// R = 0.5 cm, L = 12 cm, E h = 4.24e4 dyn/cm, nu = 0 (no axial coupling),
// so that Moens-Korteweg gives c = sqrt(E h / (2 rho R)) = 200 cm/s; a flow
// pulse of 40 ms (a wavelength of 8 cm, 32 edges of 0.25 cm) enters; the
// outlet is its characteristic impedance rho c / A. Checked:
// - the wall in 4 < z < 8 cm against its radial balance with the local
//   pressure while the pulse passes: the 16-gon's stiffness and the inertia
//   of the wall and of the fluid's radial motion;
// - the 1D model of the same tube with the membrane's law P = sqrt(pi) E h
//   / S0 (sqrt(S) - sqrt(S0)): its front speed between z = 3 and 9 cm
//   against Moens-Korteweg;
// - the 3D pulse's front speed there: 10 % slower on this mesh (6 % at 32
//   edges per circle, 0.125 cm). Four P1 elements across the radius hold
//   the axial velocity at the (nearly axially fixed) wall nodes, so the
//   outer layer's share of the pressure force goes into the wall and the
//   fluid's inertance is too large; the physical boundary layer at this
//   Womersley number (20) is 0.035 cm thick;
// - the outlet's peak pressure and flow against the 1D model's: the 3D
//   pulse attenuates more (the Womersley attenuation, about 20 % per
//   wavelength here, that the 1D model's quasi-steady friction lacks) and
//   the clamped outlet rim reflects a little. Printed, with a loose bar.

#include <kessel/lumped/generalized_alpha.h>
#include <kessel/oned/system.h>

#include "threed_test.h"

#include <algorithm>

namespace
{
  const double R = 0.5, L = 12., rho = 1.06, E = 4.24e5, h = 0.1;
  const double rho_wall = 1.;                // g/cm^3
  const double pulse = 0.04, peak_flow = 5.; // s, cm^3/s
  const double t_end = 0.12, dt = 1e-3;

  double
  inflow(const double t)
  {
    return t < pulse ? peak_flow * std::pow(std::sin(M_PI * t / pulse), 2) : 0.;
  }

  /// The time at which @p p first reaches half of its largest value.
  double
  arrival(const std::vector<double> &p, const double step)
  {
    const double half = 0.5 * *std::max_element(p.begin(), p.end());
    for (std::size_t i = 1; i < p.size(); ++i)
      if (p[i] >= half)
        return step * (i - (p[i] - half) / (p[i] - p[i - 1]));
    return -1.;
  }

  double
  peak(const std::vector<double> &v)
  {
    return *std::max_element(v.begin(), v.end());
  }

  /// The 1D model's outlet pressure and flow at the 3D steps' times, and
  /// its front speed between z = 3 and 9 cm (cm/s).
  std::tuple<std::vector<double>, std::vector<double>, double>
  oned_outlet(const double impedance, const unsigned int n_steps)
  {
    using namespace kessel;
    oned::Model    m;
    oned::Material wall;
    wall.name              = "MEMBRANE";
    wall.law               = oned::Material::Law::membrane;
    wall.density           = rho;
    wall.profile_exponent  = 9.; // the flat profile of a fast pulse
    wall.stiffness         = E * h;
    m.materials[wall.name] = wall;
    oned::Segment s;
    s.name       = "tube";
    s.length     = L;
    s.n_elements = 240;
    s.area_in = s.area_out = M_PI * R * R;
    s.material             = wall.name;
    s.outlet_condition     = "RESISTANCE";
    s.outlet_table         = "OUT";
    m.segments.push_back(s);
    const unsigned int substeps = 10;
    m.options.time_step         = dt / substeps;
    m.options.inlet_table       = "IN";
    for (unsigned int i = 0; i <= 1000; ++i)
      m.tables["IN"].push_back({1e-4 * i, inflow(1e-4 * i)});
    m.tables["IN"].push_back({10., 0.});
    m.tables["OUT"] = {{0., impedance}};
    oned::System             system(m);
    auto                     state = system.initial_state();
    lumped::GeneralizedAlpha integrator(
      system, m.options.time_step, 0.5, 1e-10, 50);
    integrator.set_increment_tolerance(1e-12);
    const unsigned int  last = system.n_nodes(0) - 1;
    std::vector<double> p, q, p3{0.}, p9{0.};
    for (unsigned int i = 0; i < n_steps * substeps; ++i)
      {
        integrator.step(state, i * m.options.time_step);
        if ((i + 1) % substeps == 0)
          {
            p.push_back(system.pressure(state.y, 0, last));
            q.push_back(state.y(system.index(0, last, 1)));
            p3.push_back(system.pressure(state.y, 0, last / 4));
            p9.push_back(system.pressure(state.y, 0, 3 * last / 4));
          }
      }
    return {p, q, 6. / (arrival(p9, dt) - arrival(p3, dt))};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double c = std::sqrt(E * h / (2. * rho * R));
  const double A = M_PI * R * R, impedance = rho * c / A;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream table("pulse.flow");
      table << std::setprecision(10);
      for (unsigned int i = 0; i <= 1000; ++i)
        table << 1e-4 * i << ' ' << inflow(1e-4 * i) << '\n';
      table << "1 0\n";
    }
  MPI_Barrier(MPI_COMM_WORLD);
  std::ostringstream prm;
  prm << std::setprecision(10) << "set Model = navier-stokes\n"
      << "subsection Built-in model\n set Radius = " << R
      << "\n set Length = " << L << "\nend\n"
      << "subsection Meshing\n set Edge size = 0.25\n"
      << " set Elements per circle = 16\nend\n"
      << "subsection Navier-Stokes\n set Time step = " << dt
      << "\n set Density = " << rho
      << "\n set Outlet conditions = outlet: RESISTANCE " << impedance
      << "\n subsection Mesh\n  set Source = cylinder\n end\n"
      << " subsection Inflow\n  set File = pulse.flow\n"
      << "  set Profile = plug\n end\n"
      << " subsection Wall\n  set Wall model = cmm\n"
      << "  set Young's modulus = " << E << "\n  set Thickness = " << h
      << "\n  set Density = " << rho_wall << "\n  set Poisson ratio = 0\n end\n"
      << " subsection Nonlinear solver\n"
         "  set Relative residual tolerance = 1e-6\n end\nend\n";
  const auto    run = parse_run(prm.str());
  std::ofstream sink;
  auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
  auto         &solver     = *simulation->solver;
  const auto   &names      = solver.cap_names();
  const auto    outlet =
    std::find(names.begin(), names.end(), "outlet") - names.begin();

  // Pressure on the axis at z = 3, 6, 9 cm; the wall nodes in 4 < z < 8
  // cm and the axis points at their heights.
  const std::vector<dealii::Point<3>> probes = {{0., 0., 3.},
                                                {0., 0., 6.},
                                                {0., 0., 9.}};
  const auto band = wall_nodes(simulation->mesh.serial, 4., 8.);
  std::vector<dealii::Point<3>> band_axis;
  for (const auto &x : band)
    band_axis.emplace_back(0., 0., x[2]);
  std::vector<double> p1{0.}, p2{0.}, p_mid, band_d, band_p, p_out, q_out;
  const unsigned int  n_steps = std::lround(t_end / dt);
  for (unsigned int step = 0; step < n_steps; ++step)
    {
      const auto report = solver.advance();
      AssertThrow(report.converged, dealii::ExcMessage("no convergence"));
      const auto values = solver.evaluate(probes);
      p1.push_back(values[0][3]);
      p_mid.push_back(values[1][3]);
      p2.push_back(values[2][3]);
      // The band's radial displacement and the pressure on the axis at its
      // nodes' heights (summed over the nodes).
      const auto d = solver.wall_displacement(band);
      const auto p = solver.evaluate(band_axis);
      band_d.push_back(0.);
      band_p.push_back(0.);
      for (std::size_t i = 0; i < band.size(); ++i)
        {
          band_d.back() += mean_radial({band[i]}, {d[i]});
          band_p.back() += p[i][3];
        }
      p_out.push_back(solver.cap_pressures()[outlet]);
      q_out.push_back(solver.cap_flows()[outlet]);
    }

  // The wall's radial balance: the 16-gon's stiffness E h / (R^2
  // cos(pi/16)) and the inertia of the wall and of the fluid's radial
  // motion u_r = (r / R) d_t, rho_s h + rho R / 2 (d_tt by central
  // differences).
  const double stiffness = E * h / (R * R * std::cos(M_PI / 16.));
  const double mass      = rho_wall * h + rho * R / 2.;
  double       laplace = 0., balance = 0.;
  for (std::size_t i = 1; i + 1 < p_mid.size(); ++i)
    if (p_mid[i] > 0.5 * peak(p_mid))
      {
        const double d_tt =
          (band_d[i + 1] - 2. * band_d[i] + band_d[i - 1]) / (dt * dt);
        const double elastic = stiffness * band_d[i];
        laplace = std::max(laplace, std::abs(elastic / band_p[i] - 1.));
        balance =
          std::max(balance, std::abs((elastic + mass * d_tt) / band_p[i] - 1.));
      }
  const double speed                = 6. / (arrival(p2, dt) - arrival(p1, dt));
  const auto [p_1d, q_1d, speed_1d] = oned_outlet(impedance, n_steps);
  const double dp                   = peak(p_out) / peak(p_1d) - 1.;
  const double dq                   = peak(q_out) / peak(q_1d) - 1.;
  root_out() << std::fixed << std::setprecision(2)
             << "wall in 4 < z < 8 cm while the pulse passes z = 6 cm: the "
                "pressure against its stiffness and inertia within 3 %: "
             << (balance < 0.03 ? "yes" : "NO")
             << "; against the stiffness alone within 5 %: "
             << (laplace < 0.05 ? "yes" : "NO") << '\n'
             << "Moens-Korteweg c = " << c << " cm/s; the 1D model's front "
             << "within 2 %: "
             << (std::abs(speed_1d / c - 1.) < 0.02 ? "yes" : "NO")
             << "; the 3D pulse's " << speed / c
             << " of it, between 0.85 and 1.03: "
             << (speed / c > 0.85 && speed / c < 1.03 ? "yes" : "NO") << '\n'
             << "outlet peaks of the 3D model over the 1D model's: pressure "
             << 1. + dp << ", flow " << 1. + dq << ", within 25 %: "
             << (std::abs(dp) < 0.25 && std::abs(dq) < 0.25 ? "yes" : "NO")
             << '\n';
}
