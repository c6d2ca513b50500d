#ifndef KESSEL_ONED_SIMULATION_H
#define KESSEL_ONED_SIMULATION_H

#include <kessel/oned/model.h>
#include <kessel/periodicity/analysis.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::oned
{
  struct RunOptions
  {
    /// Run cycle by cycle until every RCR and coronary outlet is periodic (0:
    /// run SOLVEROPTIONS' maxSteps).
    double       until_periodic_tolerance = 0.;
    unsigned int maximum_cycles           = 100;
    /**
     * Generalised-alpha spectral radius. 0 (still second order) annihilates
     * the under-resolved wave modes excited by an impulsive start within a
     * few steps, as svOneDSolver's backward Euler does; 0.5 leaves them
     * ringing for hundreds of steps.
     */
    double      rho_infinity     = 0.;
    std::string output_directory = ".";
    /// Also write VTU files of the saved states and a PVD (for ParaView).
    bool write_vtu = false;
    /// Write checkpoint-<step>.bin into the output directory (the newest
    /// two are kept): at the end of every cycle of a run until periodic,
    /// and in any run whenever checkpoint_minutes of wall time have passed
    /// since its start or the last checkpoint.
    bool checkpoints = false;
    /// Wall time between checkpoints (minutes; 0: only at cycle ends).
    double checkpoint_minutes = 30.;
    /// Continue from the newest readable checkpoint there.
    bool resume = false;
  };

  /// The solution along one segment at the end of a run (CGS): node
  /// positions z from the segment inlet (cm), flow (cm^3/s), area (cm^2),
  /// pressure (dyn/cm^2).
  struct SegmentSolution
  {
    std::vector<double> z, flow, area, pressure;
  };

  struct RunSummary
  {
    unsigned int                           n_steps                 = 0;
    unsigned int                           n_cycles                = 0;
    unsigned int                           total_newton_iterations = 0;
    std::unique_ptr<periodicity::Analysis> periodicity;
    /// The state at the end of the run (with run-until-periodic, the end of
    /// the periodic cycle, i.e. phase 0 of the next): per segment, and each
    /// RCR outlet's capacitor pressure (dyn/cm^2) by outlet name. A 3D run
    /// starts from it (initial::OneDInitialCondition).
    std::vector<SegmentSolution>  final_solution;
    std::map<std::string, double> final_capacitor_pressures;
    /// The states of every other linear outlet network (a coronary's
    /// P_Ca and dP_Cc, dyn/cm^2) by outlet name.
    std::map<std::string, std::vector<double>> final_outlet_states;
  };

  /**
   * Runs a 1D model and writes, into the output directory:
   * - svOneDSolver's text files <MODEL><segment>_{flow,area,pressure}.dat
   *   (a line per node from inlet to outlet, a column per saved state, the
   *   first column at the start; with run-until-periodic the saved states of
   *   the last, periodic cycle);
   * - outlets.csv: time, Q_<segment>, p_<segment> of every outlet at every
   *   step (cm^3/s, dyn/cm^2), the layout of `kessel periodicity`;
   * - periodicity.csv when running until periodic;
   * - with write_vtu (or OUTPUT VTK/BOTH), <MODEL>_NNNNN.vtu for the same
   *   saved states and <MODEL>.pvd.
   * Progress and the periodicity report go to @p log. A failure (negative
   * area, no Newton convergence) stops the run with a message, after the
   * outlet history so far has been written.
   */
  RunSummary
  run(const Model &model, const RunOptions &options, std::ostream &log);
} // namespace kessel::oned

#endif
