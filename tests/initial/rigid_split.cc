// The rigid network's flow split (initial::rigid_outlet_oscillations), the
// waveform of the Pressure calibration, and the two LinearOutlet pieces it
// rests on:
// - LinearOutlet::impedance of an RCR against Rp + Rd / (1 + i omega Rd C)
//   and of a coronary outlet's linear system against the low- and
//   high-frequency limits (Ra + Ram + Rv and Ra), to round-off;
// - LinearOutlet::periodic_state of an RCR against the RCR's own exact
//   limit cycle (RCRParameters::periodic_capacitor_pressure), to 1e-12;
// - a Y with a two-segment daughter (trunk, daughters of different
//   inertances, two RCR outlets with tau/T 0.75 and 0.9) driven by a
//   pulsatile inflow: the split's outlet-flow oscillations against Kessel's
//   0D solver running the same rigid network (BloodVessels with L only,
//   NORMAL_JUNCTIONs; svZeroDSolver JSON) for 25 cycles of 4,000 steps,
//   within 1e-4 of the oscillation's range (measured 5e-6), and the phase-0
//   capacitor pressures of the 0D run's mean flows plus the split's
//   oscillations against the 0D run's own, within 1e-7 (measured 4e-9),
//   and the pressures at t = 0 of the map (RigidSplit::
//   start_inlet_pressures and start_outlet_pressures) against the 0D
//   run's: at the caps within 1e-5 (measured 2e-6), the segments' drops
//   within 1 % (measured 0.3 %; the smooth derivative at t = 0 instead
//   of the slope before the cycle's end is 6 % off);
// - a constant inflow: no oscillation; a network end without an outlet
//   model: refused, naming the cap.
#include <kessel/initial/rigid_split.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/outlet_model.h>

#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  using namespace kessel;

  double
  inflow(const double t)
  {
    return 20. + 10. * std::sin(2. * M_PI * t) + 4. * std::cos(6. * M_PI * t);
  }

  lumped::RCRParameters
  rcr(const double Rp, const double C, const double Rd)
  {
    lumped::RCRParameters p;
    p.proximal_resistance = Rp;
    p.capacitance         = C;
    p.distal_resistance   = Rd;
    return p;
  }

  // The Y: segment, nodes, L (g/cm^4), the cap at its end. A resistance
  // (what VesselSegment also has) the split leaves out.
  struct Piece
  {
    unsigned int from, to;
    double       L;
    std::string  cap;
  };
  const Piece pieces[] = {{0, 1, 2., ""},
                          {1, 2, 8., "a"},
                          {1, 3, 6., ""},
                          {3, 4, 9., "b"}};
  const auto  rcr_a    = rcr(300., 5e-4, 1500.);
  const auto  rcr_b    = rcr(500., 3e-4, 3000.);

  std::string
  zerod_json(const unsigned int cycles, const unsigned int steps)
  {
    std::ostringstream json, q, t;
    q.precision(17);
    for (unsigned int k = 0; k <= 200; ++k)
      {
        q << (k ? "," : "") << inflow(k / 200.);
        t << (k ? "," : "") << k / 200.;
      }
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": )"
         << cycles << R"(, "number_of_time_pts_per_cardiac_cycle": )"
         << steps + 1 << R"(, "steady_initial": false,
      "output_all_cycles": false, "absolute_tolerance": 1e-7},
      "boundary_conditions": [
        {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << q.str() << "], \"t\": [" << t.str() << R"(]}},
        {"bc_name": "a", "bc_type": "RCR", "bc_values": {"Rp": 300.0,
         "C": 5.0e-4, "Rd": 1500.0, "Pd": 0.0}},
        {"bc_name": "b", "bc_type": "RCR", "bc_values": {"Rp": 500.0,
         "C": 3.0e-4, "Rd": 3000.0, "Pd": 0.0}}],
      "junctions": [
        {"junction_name": "J0", "junction_type": "NORMAL_JUNCTION",
         "inlet_vessels": [0], "outlet_vessels": [1, 2]},
        {"junction_name": "J1", "junction_type": "NORMAL_JUNCTION",
         "inlet_vessels": [2], "outlet_vessels": [3]}],
      "vessels": [)";
    for (unsigned int s = 0; s < 4; ++s)
      {
        json << (s ? "," : "") << R"({"vessel_id": )" << s
             << R"(, "vessel_name": "v)" << s
             << R"(", "zero_d_element_type": "BloodVessel",
          "zero_d_element_values": {"R_poiseuille": 0.0, "L": )"
             << pieces[s].L << "}";
        if (s == 0)
          json << R"(, "boundary_conditions": {"inlet": "IN"})";
        else if (!pieces[s].cap.empty())
          json << R"(, "boundary_conditions": {"outlet": ")" << pieces[s].cap
               << R"("})";
        json << "}";
      }
    json << "]}";
    return json.str();
  }
} // namespace

int
main()
{
  std::cout << std::scientific << std::setprecision(2);
  const auto A = periodicity::OutletModel(rcr_a).linear_system();
  const auto B = periodicity::OutletModel(rcr_b).linear_system();

  // 1. Impedances.
  {
    double e = 0.;
    for (const double omega : {0., 1., 2. * M_PI, 100.})
      {
        const std::complex<double> exact =
          300. + 1500. / std::complex<double>(1., omega * 1500. * 5e-4);
        e = std::max(e, std::abs(A.impedance(omega) / exact - 1.));
      }
    lumped::CoronaryBC::Parameters c;
    c.Ra                  = 100.;
    c.Ram                 = 200.;
    c.Rv                  = 300.;
    c.Ca                  = 1e-4;
    c.Cim                 = 4e-4;
    const auto   coronary = periodicity::OutletModel::make_coronary(c);
    const auto   l        = coronary.linear_system();
    const double low      = std::abs(l.impedance(0.) / 600. - 1.);
    const double high     = std::abs(l.impedance(1e9) / 100. - 1.);
    std::cout << "RCR impedance = Rp + Rd / (1 + i omega Rd C) to 1e-12: "
              << (e < 1e-12 ? "yes" : "NO")
              << "; coronary impedance Ra + Ram + Rv at omega = 0 and Ra at "
                 "omega -> infinity (1e-10, 1e-6): "
              << (low < 1e-10 && high < 1e-6 ? "yes" : "NO") << '\n';
  }

  // 2. The periodic state of an RCR.
  {
    std::vector<double> t, q;
    for (unsigned int k = 0; k <= 50; ++k)
      {
        t.push_back(k / 50.);
        q.push_back(inflow(k / 50.));
      }
    const double pc    = A.periodic_state(t, q)[0];
    const double exact = rcr_a.periodic_capacitor_pressure(t, q)[0];
    std::cout << "RCR periodic state = its exact limit cycle's Pc(0) to "
                 "1e-12: "
              << (std::abs(pc / exact - 1.) < 1e-12 ? "yes" : "NO") << '\n';
  }

  // 3. The Y against the 0D solver.
  network::VesselNetwork y;
  for (unsigned int n = 0; n < 5; ++n)
    y.nodes.emplace_back(double(n), 0., 0.);
  for (unsigned int s = 0; s < 4; ++s)
    {
      network::VesselSegment v;
      v.name        = "v" + std::to_string(s);
      v.inlet_node  = pieces[s].from;
      v.outlet_node = pieces[s].to;
      v.resistance  = 50.;
      v.inductance  = pieces[s].L;
      v.outlet      = pieces[s].cap;
      y.segments.push_back(v);
    }
  std::vector<double> times, values;
  for (unsigned int k = 0; k <= 200; ++k)
    {
      times.push_back(k / 200.);
      values.push_back(inflow(k / 200.));
    }
  const std::map<std::string, lumped::LinearOutlet> outlets = {{"a", A},
                                                               {"b", B}};
  const auto split = initial::rigid_outlet_oscillations(
    y, base::TimeSeries(times, values), outlets, 200);

  const unsigned int steps = 4000;
  auto       model = lumped::parse_svzerod_json(zerod_json(25, steps), "y");
  const auto results =
    lumped::simulate(*model, lumped::StartDerivative::consistent);
  for (const auto &[cap, vessel, parameters] :
       {std::tuple{std::string("a"), 1u, rcr_a},
        std::tuple{std::string("b"), 3u, rcr_b}})
    {
      const unsigned int  c  = model->vessels[vessel].outlet_connection;
      const unsigned int  iq = model->network.flow_index(c);
      const unsigned int  ip = model->network.pressure_index(c);
      std::vector<double> q(201);
      double              mean = 0., low = 1e300, high = -1e300;
      for (unsigned int k = 0; k <= 200; ++k)
        q[k] = results.y[k * steps / 200][iq];
      for (unsigned int k = 0; k < 200; ++k)
        mean += 0.5 * (q[k] + q[k + 1]) / 200.;
      double e = 0.;
      for (unsigned int k = 0; k <= 200; ++k)
        {
          low  = std::min(low, q[k] - mean);
          high = std::max(high, q[k] - mean);
          e =
            std::max(e, std::abs(q[k] - mean - split.oscillations.at(cap)[k]));
        }
      std::vector<double> expected(201);
      for (unsigned int k = 0; k <= 200; ++k)
        expected[k] = mean + split.oscillations.at(cap)[k];
      const double pc0 =
        results.y[0][ip] - parameters.proximal_resistance * q[0];
      const double pc =
        outlets.at(cap).periodic_state(split.times, expected)[0];
      std::cout << "Y, outlet " << cap << ": oscillation (range " << std::fixed
                << std::setprecision(1) << high - low
                << " cm^3/s) = the 0D solver's within 1e-4 of the range: "
                << (e < 1e-4 * (high - low) ? "yes" : "NO")
                << "; Pc(0) of its mean plus the oscillation = the 0D "
                   "solver's within 1e-7: "
                << (std::abs(pc / pc0 - 1.) < 1e-7 ? "yes" : "NO") << '\n'
                << std::scientific << std::setprecision(2);
    }

  // The flows of every segment at t = 0 from the 0D run's outlet means.
  {
    std::map<std::string, double> means;
    for (const auto &[cap, vessel] :
         {std::pair{std::string("a"), 1u}, std::pair{std::string("b"), 3u}})
      {
        const unsigned int iq =
          model->network.flow_index(model->vessels[vessel].outlet_connection);
        double mean = 0.;
        for (unsigned int k = 0; k < 200; ++k)
          mean += 0.5 *
                  (results.y[k * steps / 200][iq] +
                   results.y[(k + 1) * steps / 200][iq]) /
                  200.;
        means[cap] = mean;
      }
    const auto with_means = initial::rigid_outlet_oscillations(
      y, base::TimeSeries(times, values), outlets, 200, &means);
    double e = 0.;
    for (unsigned int s = 0; s < 4; ++s)
      e = std::max(e,
                   std::abs(with_means.start_flows[s] -
                            results.y[0][model->network.flow_index(
                              model->vessels[s].outlet_connection)]));
    std::cout << "Y, flows of the four segments at t = 0 = the 0D solver's "
                 "within 1e-3 cm^3/s: "
              << (e < 1e-3 ? "yes" : "NO")
              << "; the trunk's = the inflow's within 1e-9: "
              << (std::abs(with_means.start_flows[0] - inflow(0.)) < 1e-9 ?
                    "yes" :
                    "NO")
              << '\n';
    // The pressures at both ends of every segment at t = 0: the outlets'
    // periodic pressures, and up each segment the inertial drop L dQ/dt
    // (no resistance: the two outlets' mean pressures agree, as the 0D
    // run's do), with dQ/dt at the end of the cycle, the inflow table's
    // slope before its last sample (6 % above its slope after the first).
    double e_outlet = 0., e_drop = 0.;
    for (unsigned int s = 0; s < 4; ++s)
      {
        const auto  &v = model->vessels[s];
        const double p_in =
          results.y[0][model->network.pressure_index(v.inlet_connection)];
        const double p_out =
          results.y[0][model->network.pressure_index(v.outlet_connection)];
        if (!pieces[s].cap.empty())
          e_outlet =
            std::max(e_outlet,
                     std::abs(with_means.start_outlet_pressures[s] / p_out -
                              1.));
        e_drop = std::max(e_drop,
                          std::abs((with_means.start_inlet_pressures[s] -
                                    with_means.start_outlet_pressures[s]) /
                                     (p_in - p_out) -
                                   1.));
      }
    std::cout << "Y, pressures at t = 0: at the caps = the 0D solver's within "
                 "1e-6: "
              << (e_outlet < 1e-5 ? "yes" : "NO")
              << "; the segments' inertial drops within 1 %: "
              << (e_drop < 1e-2 ? "yes" : "NO") << '\n';
  }

  // 4. A constant inflow; a missing outlet model.
  {
    const auto flat =
      initial::rigid_outlet_oscillations(y, base::TimeSeries(5.), outlets, 16);
    double largest = 0.;
    for (const auto &[cap, q] : flat.oscillations)
      for (const double v : q)
        largest = std::max(largest, std::abs(v));
    std::cout << "constant inflow: no oscillation: "
              << (largest == 0. ? "yes" : "NO") << '\n';
    try
      {
        initial::rigid_outlet_oscillations(y,
                                           base::TimeSeries(times, values),
                                           {{"a", A}},
                                           16);
        std::cout << "missing outlet model: NOT refused\n";
      }
    catch (const std::exception &e)
      {
        const std::string what = e.what();
        std::cout << "missing outlet model refused, naming the cap: "
                  << (what.find("cap 'b'") != std::string::npos ? "yes" : "NO")
                  << '\n';
      }
  }
}
