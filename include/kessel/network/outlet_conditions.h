#ifndef KESSEL_NETWORK_OUTLET_CONDITIONS_H
#define KESSEL_NETWORK_OUTLET_CONDITIONS_H

#include <deal.II/base/parameter_handler.h>

#include <kessel/base/time_series.h>
#include <kessel/lumped/coronary.h>
#include <kessel/lumped/linear_outlet.h>
#include <kessel/lumped/windkessel.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace kessel::network
{
  /**
   * The outlet boundary condition of one cap, as every reader delivers it
   * (the inline `Outlet conditions` list, SimVascular's rcrt.dat and
   * resistance.dat, Kessel's JSON layout, an svMultiPhysics solver.xml), so
   * that the 0D, 1D and 3D solvers never see a file format. CGS.
   */
  struct OutletCondition
  {
    /// RCR (values Rp, C, Rd, Pd), RESISTANCE (R, Pd), PRESSURE (P),
    /// CORONARY (Ra1, Ra2, Rv1, Ca, Cc, P_v: svZeroDSolver's names) or LPN
    /// (no values: lpn_file and lpn_inlet).
    std::string         type;
    std::vector<double> values;
    /// CORONARY: the intramyocardial pressure Pim(t) (s, dyn/cm^2),
    /// periodic over the table's span.
    std::vector<double> pim_times, pim_values;
    /// A time-dependent distal pressure (RCR, RESISTANCE): times in s and
    /// Pd in dyn/cm^2, periodic over the table's span; empty when Pd is
    /// the constant in values.
    std::vector<double> pd_times, pd_values;
    /// LPN: an svZeroDSolver JSON network and its FLOW boundary condition
    /// that takes the outlet flow (empty: its only one).
    std::string lpn_file, lpn_inlet;
    /// Where it was read, for errors: the file (or `Outlet conditions`)
    /// and the item in it (`FILE:LINE`, `FILE, rcr outlet 'cap'`).
    std::string source, origin;

    /// The RCR's parameters, its Pd(t) table included (type RCR only).
    lumped::RCRParameters
    rcr() const;

    /// The coronary's parameters with its Pim(t) (type CORONARY only).
    lumped::CoronaryBC::Parameters
    coronary() const;

    /// The LPN's network as a linear outlet (lumped::
    /// read_linear_outlet_network(); its tables periodic with @p period, s).
    lumped::LinearOutlet
    network(const double period) const;

    /// LPN: whether its network is linear and time-invariant (a
    /// LinearOutlet); if not, it is coupled through its own 0D blocks
    /// (coupling::LumpedOutlet) and its periodic state found by shooting.
    bool
    linear_network(const double period) const;

    /// The distal pressure (RCR, RESISTANCE) as a constant or a table.
    base::TimeSeries
    distal_pressure() const;
  };

  /// Outlet conditions by cap name.
  using OutletConditions = std::map<std::string, OutletCondition>;

  /**
   * Parses `cap: RCR Rp C Rd Pd; cap: RESISTANCE R Pd; cap: PRESSURE P;
   * cap: CORONARY Ra1 Ra2 Rv1 Ca Cc PIM_FILE [P_v]; cap: LPN FILE.json
   * [INLET]` (dyn s/cm^5, cm^5/dyn, dyn/cm^2; a missing Pd or P_v is 0;
   * PIM_FILE a two-column `t Pim` table, FILE.json an svZeroDSolver
   * network whose FLOW condition INLET takes the outlet flow, both
   * relative to @p directory).
   */
  OutletConditions
  parse_outlet_conditions(const std::string &text,
                          const std::string &directory = "");

  /**
   * Reads outlet conditions from a file, by its form:
   * - SimVascular's `rcrt.dat` (read_rcrt_dat()),
   * - SimVascular's `resistance.dat` (lines `face R [Pd]`),
   * - Kessel's JSON layout (.json; outlet_conditions_json()).
   * Several files may be given, separated by commas (an rcrt.dat and a
   * resistance.dat of one project); a cap in two of them is an error.
   * @p outlet_faces_file names the faces of an rcrt.dat without names
   * (empty: the file `outlets` beside it).
   */
  OutletConditions
  read_outlet_conditions(const std::string &filenames,
                         const std::string &outlet_faces_file = "");

  /**
   * SimVascular's rcrt.dat: a first line with the largest number of Pd
   * samples, then per outlet a block `n`, [the face name], Rp, C, Rd and
   * n lines `t Pd` (the GUI writes the names; svSolver's older files and
   * SimVascular's 1D generator do not, and their blocks follow the face
   * names of @p outlet_faces_file, one per line, in order). A table whose
   * Pd values differ is kept as Pd(t).
   */
  OutletConditions
  read_rcrt_dat(const std::string &filename,
                const std::string &outlet_faces_file = "");

  /// SimVascular's resistance.dat: lines `face R [Pd]`.
  OutletConditions
  read_resistance_dat(const std::string &filename);

  /**
   * Kessel's JSON layout of outlet conditions (the outlet_bcs.json a 3D
   * run writes, and the BC.json of `kessel periodicity`):
   * `{"period_s": T, "rcr": {cap: {"Rp", "C", "Rd", "Po"}}, "resistance":
   * {cap: {"R", "Po"}}, "pressure": {cap: {"P"}}, "coronary": {cap: {"Ra1",
   * "Ra2", "Rv1", "Ca", "Cc", "P_v", "t": [...], "Pim": [...]}}}` (the
   * coronary as svZeroDSolver's CORONARY bc_values), "lpn": {cap: {"file",
   * "inlet"}} (the file relative to the JSON's directory); a time-dependent
   * distal pressure is `"Pd": {"t": [...], "values": [...]}`, and a number
   * under "Pd" is read like "Po". Other keys (Pc0, cap_area_cm2, units, ...)
   * are ignored.
   */
  OutletConditions
  read_outlet_conditions_json(const std::string &filename);

  /**
   * The JSON layout of @p conditions (read back by
   * read_outlet_conditions_json()); @p period (s) is written as period_s
   * if positive, @p pc0 as each RCR's initial capacitor pressure Pc0
   * (dyn/cm^2; default its distal pressure at t = 0).
   */
  nlohmann::ordered_json
  outlet_conditions_json(const OutletConditions              &conditions,
                         const double                         period,
                         const std::map<std::string, double> &pc0 = {});

  /**
   * Declares `Outlet conditions` (the inline list, described by
   * @p description), `Outlet conditions file` and `Outlet faces file` in
   * the current subsection of @p prm.
   */
  void
  declare_outlet_condition_entries(dealii::ParameterHandler &prm,
                                   const std::string        &description);

  /**
   * The outlet conditions of the current subsection (@p subsection in
   * messages): the inline list or the files (relative to @p directory),
   * not both; empty if neither is given.
   */
  OutletConditions
  parse_outlet_condition_entries(dealii::ParameterHandler &prm,
                                 const std::string        &directory,
                                 const std::string        &subsection);

  /**
   * Checks that every cap of @p outlet_caps has a condition and that every
   * condition names one of them; the errors name the cap, where its
   * condition was read and the caps of @p model.
   */
  void
  check_outlet_conditions(const OutletConditions         &conditions,
                          const std::vector<std::string> &outlet_caps,
                          const std::string              &model);
} // namespace kessel::network

#endif
