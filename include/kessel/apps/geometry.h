#ifndef KESSEL_APPS_GEOMETRY_H
#define KESSEL_APPS_GEOMETRY_H

#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * `kessel mesh SURFACE.vtp|cylinder|bifurcation|aorta [--face-names F]
   * [--edge-size H] [--cap-size-factor F] [--parameters FILE.prm]
   * --output DIR`: a tetrahedral mesh in DIR (mesh.vtu, mesh-surfaces/,
   * faces.txt, mesh_summary.json; built-in models also centerline.vtp).
   */
  int
  mesh_command(const std::vector<std::string> &arguments, std::ostream &log);

  /**
   * `kessel network CENTERLINE.vtp|cylinder|bifurcation|aorta
   * [--caps SURFACE.vtp|mesh_summary.json] [--face-names F]
   * --parameters FILE.prm --output DIR`: the 1D (svOneDSolver .in) and 0D
   * (svZeroDSolver JSON) models of a centreline, and segments.csv.
   */
  int
  network_command(const std::vector<std::string> &arguments, std::ostream &log);

  /**
   * `kessel centerline SURFACE.vtp|MESH|cylinder|... [--face-names F]
   * [--surface S.vtp] [--inlet FACE] [--length-unit U] [--edge-size H]
   * [--spacing S] --output CL.vtp`: the centreline computed on the volume
   * mesh (a surface is meshed first), in VMTK's layout.
   */
  int
  centerline_command(const std::vector<std::string> &arguments,
                     std::ostream                   &log);
} // namespace kessel::apps

#endif
