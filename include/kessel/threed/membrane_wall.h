#ifndef KESSEL_THREED_MEMBRANE_WALL_H
#define KESSEL_THREED_MEMBRANE_WALL_H

#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/threed/cell_kernel.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kessel::threed
{
  /**
   * The vessel wall of the 3D model (CGS): rigid (no slip), or a thin
   * linear-elastic membrane of the coupled momentum method (Figueroa et al.
   * 2006) whose velocity is the fluid velocity at the wall. The membrane
   * moves by small displacements on the fixed fluid mesh; its inertia,
   * stiffness and an optional tissue support enter the momentum equation
   * as a boundary integral over the wall faces.
   */
  struct WallParameters
  {
    /// false: rigid walls (no slip); true: the coupled momentum method.
    bool   cmm            = false;
    double youngs_modulus = 7e6; ///< E (dyn/cm^2)
    double thickness      = 0.1; ///< h (cm)
    double poisson_ratio  = 0.5; ///< nu (dimensionless)
    double density        = 1.0; ///< rho_s (g/cm^3)
    double tissue_support = 0.;  ///< k_s (dyn/cm^3): traction -k_s d
    /// p0 (dyn/cm^2): the pressure at which the wall has its meshed shape
    /// (an image-based vessel is loaded); the membrane holds p - p0.
    double prestress = 0.;
    /// Where E and h vary (WallPropertyField): the uniform values above,
    /// per wall face, or a point field of a surface file.
    enum class Properties
    {
      uniform,
      per_face,
      file
    } properties = Properties::uniform;
    /// per face: (E, h) by wall face name; faces not listed are uniform.
    std::map<std::string, std::pair<double, double>> face_properties;
    /// file: the .vtp (absolute once resolved), its point arrays of E
    /// (dyn/cm^2) and h (in the mesh's length unit), and cm per length unit.
    std::string properties_file;
    std::string modulus_array   = "Young_Mod";
    std::string thickness_array = "thickness";
    double      cm_per_unit     = 1.;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
    /// The properties file relative to @p directory (the parameter file's),
    /// its lengths in the mesh's unit of @p cm_per_unit.
    void
    resolve_file(const std::string &directory, double cm_per_unit);
  };

  /**
   * The membrane's terms on one wall face of a cell: subtracts from
   * @p cell_rhs the residual
   *   rho_s h (w, u_t) + h (eps(w), D eps(d)) + k_s (w, d) + p0 (w, n)
   * (u_t at n+alpha_m in @p rate, the wall displacement d at n+alpha_f in
   * @p displacement, both at the cell's dofs) and, given @p cell_matrix,
   * adds its tangent with d(u_t)/du_{n+1} = @p cm and d(d)/du_{n+1} =
   * @p cd. eps holds the in-plane strains and the transverse shears of the
   * face's own frame (e1, e2 in the face, e3 its normal):
   * (d1,1, d2,2, d1,2 + d2,1, d3,1, d3,2); D is plane stress with the
   * shear correction 5/6 on the transverse shears, as svMultiPhysics'
   * CMM. E and h at the face's quadrature points are @p at_q (the
   * wall's other properties are @p wall's). On a faceted tube a radial
   * displacement of the nodes has in-plane components in each face's frame:
   * that is where the hoop strain d/r comes from.
   */
  void
  add_membrane_terms(const dealii::FEFaceValues<3>                &face_values,
                     const DofTable                               &dof,
                     const dealii::Vector<double>                 &displacement,
                     const dealii::Vector<double>                 &rate,
                     const WallParameters                         &wall,
                     const std::vector<std::pair<double, double>> &at_q,
                     double                                        cm,
                     double                                        cd,
                     dealii::FullMatrix<double>                   *cell_matrix,
                     dealii::Vector<double>                       &cell_rhs);
} // namespace kessel::threed

#endif
