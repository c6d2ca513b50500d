// A membrane wall (coupled momentum method) under steady flow: the built-in
// cylinder (R = 0.5 cm, L = 4 cm) with a resistance outlet, stepped to its
// steady state. Its rims on both caps are clamped. The faceted tube (16
// sides) holds the hoop stress p R cos(pi/16) / h (the pressure on the
// chords); whatever axial stress the clamped rims set, Hooke's law of the
// membrane gives the hoop strain d_r / R = (1 - nu^2) sigma_theta / E - nu
// eps_z with the axial strain eps_z, which lies between 0 (a tethered tube)
// and -nu sigma_theta / E (free ends). The wall nodes of the middle half
// against that law of the local pressure on the axis; single nodes
// scatter by the irregular triangles (2.6 % at 16 and at 32 sides; the
// mean converges). While the wall fills, the caps' flows do not balance;
// with the wall's volume rate they do (continuity holds on the whole
// boundary). The wall charged statically from the steady pressure
// (NavierStokes::charge_wall, the mapped start's) holds the stepped state's
// volume; its compliance (the wall under a unit pressure) times the
// pressure holds it too. Run on 1 and 2 ranks (same output).

#include "threed_test.h"


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double       R = 0.5, L = 4., E = 1e6, h = 0.05, nu = 0.3;
  std::ostringstream prm;
  prm << "set Model = navier-stokes\n"
      << "subsection Built-in model\n set Radius = " << R
      << "\n set Length = " << L << "\nend\n"
      << "subsection Meshing\n set Edge size = 0.25\n"
      << " set Elements per circle = 16\nend\n"
      << "subsection Navier-Stokes\n set Time step = 0.02\n"
      << " set rho_infinity = 0\n"
      << " set Outlet conditions = outlet: RESISTANCE 1000\n"
      << " subsection Mesh\n  set Source = cylinder\n end\n"
      << " subsection Inflow\n  set Steady flow = 1\n end\n"
      << " subsection Wall\n  set Wall model = cmm\n"
      << "  set Young's modulus = " << E << "\n  set Thickness = " << h
      << "\n  set Poisson ratio = " << nu << "\n end\n"
      << " subsection Nonlinear solver\n  set Tangent = every iteration\n"
         "  set Relative residual tolerance = 1e-8\n"
         "  set Absolute residual tolerance = 1e-12\n"
         "  set Increment tolerance = 1e-8\n end\n"
      << " subsection Linear solver\n  set Tolerance = 1e-9\n end\nend\n";
  const auto    run = parse_run(prm.str());
  std::ofstream sink;
  auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
  auto         &solver     = *simulation->solver;

  // The wall fills with the time constant R_out C_wall = 1000 * 2 pi R^3 L
  // / (E h) = 0.063 s; 40 steps of 0.02 s are 13 of them.
  double cap_imbalance = 0., balance = 0., first_wall_flow = 0.;
  for (unsigned int step = 0; step < 40; ++step)
    {
      const auto report = solver.advance();
      AssertThrow(report.converged, dealii::ExcMessage("no convergence"));
      if (step == 0)
        first_wall_flow = report.wall_flow;
      cap_imbalance =
        std::max(cap_imbalance,
                 std::abs(report.mass_balance - report.wall_flow));
      balance = std::max(balance, report.relative_mass_balance);
    }

  // Wall nodes (not on a cap) in the middle half.
  const auto nodes = wall_nodes(simulation->mesh.serial, 0.25 * L, 0.75 * L);
  std::vector<dealii::Point<3>> axis;
  for (const auto &x : nodes)
    axis.emplace_back(0., 0., x[2]);
  const auto d = solver.wall_displacement(nodes);
  const auto p = solver.evaluate(axis);
  // The axial strain by a least-squares line d_z(z).
  double sz = 0., szz = 0., sd = 0., szd = 0.;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const double z = nodes[i][2];
      sz += z;
      szz += z * z;
      sd += d[i][2];
      szd += z * d[i][2];
    }
  const double n      = nodes.size();
  const double strain = (n * szd - sz * sd) / (n * szz - sz * sz);
  // Hooke's law of the membrane with the hoop stress of the 16-gon, p R
  // cos(pi/16) / h, and the axial stress sigma_z, which the clamped rims
  // set: eps_theta = (sigma_theta - nu sigma_z) / E, eps_z = (sigma_z - nu
  // sigma_theta) / E, so eps_theta = (1 - nu^2) sigma_theta / E - nu
  // eps_z, whatever sigma_z is.
  const double polygon = std::cos(M_PI / 16.);
  double       largest = 0., mean = 0., hoop = 0.;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      dealii::Tensor<1, 3> radial({nodes[i][0], nodes[i][1], 0.});
      radial /= radial.norm();
      const double laplace = p[i][3] * R * R / (E * h);
      const double hooke = (1. - nu * nu) * polygon * laplace - nu * strain * R;
      const double error = (d[i] * radial - hooke) / hooke;
      mean += error / n;
      largest = std::max(largest, std::abs(error));
      hoop += laplace / R / n;
    }
  auto &out = root_out();
  out << std::fixed << std::setprecision(1) << nodes.size()
      << " wall nodes in the middle half; radial displacement against "
         "Hooke's law of the 16-gon's hoop stress p R cos(pi/16) / h with "
         "the measured axial strain: mean error "
      << 100. * mean
      << " %, within 0.5 %: " << (std::abs(mean) < 0.005 ? "yes" : "NO")
      << "; largest " << 100. * largest
      << " %, within 3 %: " << (largest < 0.03 ? "yes" : "NO") << '\n'
      << "axial strain between 0 (tethered) and -nu p R / (E h) (free): "
      << (strain < 0. && -strain < nu * hoop ? "yes" : "NO") << '\n'
      << std::setprecision(2)
      << "wall volume rate at step 1 over the inflow: " << first_wall_flow
      << " (the caps alone do not balance)\n"
      << "caps alone, largest imbalance above 1e-3 cm^3/s: "
      << (cap_imbalance > 1e-3 ? "yes" : "NO")
      << "; caps and wall, largest relative imbalance below 1e-6: "
      << (balance < 1e-6 ? "yes" : "NO") << '\n';

  // The static charge of the wall from the steady pressure (what a mapped
  // start does) against the stepped steady state.
  const double stepped = solver.wall_volume_change();
  const double charged = solver.charge_wall();
  out << std::scientific << std::setprecision(3)
      << "wall volume at the steady state " << stepped
      << " cm^3; charged statically from its pressure, within 1e-4: "
      << (std::abs(charged - stepped) < 1e-4 * stepped ? "yes" : "NO") << '\n';

  // The wall's compliance (a uniform unit pressure): the charge is linear
  // in the pressure, nearly uniform here (the Poiseuille drop is 0.7 % of
  // the outlet's pressure, and its odd part adds no volume). Against the
  // tethered 16-gon, whose area grows by 16 sin(pi/8) R d_r, less the shear
  // layers at the clamped rims: without bending, the radial balance
  // kappa mu h w'' - E h w / ((1 - nu^2) R^2) + p = 0 (kappa = 5/6) lets w
  // rise from the rim over l = R sqrt(5 (1 - nu) / 12), and each rim takes
  // l of the length.
  const double compliance = solver.wall_compliance();
  const double middle =
    solver.evaluate({dealii::Point<3>(0., 0., 0.5 * L)})[0][3];
  const double layer    = R * std::sqrt(5. * (1. - nu) / 12.);
  const double tethered = 16. * std::sin(M_PI / 8.) * R * R * R *
                          (L - 2. * layer) * (1. - nu * nu) * polygon / (E * h);
  out << "wall compliance " << compliance
      << " cm^5/dyn: the charged volume against it times the pressure at "
         "mid-length within 1e-3: "
      << (std::abs(charged / (compliance * middle) - 1.) < 1e-3 ? "yes" : "NO")
      << "; against the tethered 16-gon's with the rims' shear layers "
      << tethered << ", within 3 %: "
      << (std::abs(compliance / tethered - 1.) < 0.03 ? "yes" : "NO")
      << "; displacement kept: "
      << (std::abs(solver.wall_volume_change() - charged) < 1e-12 * charged ?
            "yes" :
            "NO")
      << '\n';
}
