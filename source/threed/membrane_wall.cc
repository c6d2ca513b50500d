// The vessel wall of the coupled momentum method: a thin linear-elastic
// membrane on the wall faces, moving with the fluid at the wall.
#include <kessel/base/atomic_file.h>
#include <kessel/threed/membrane_wall.h>

#include <array>
#include <cmath>
#include <sstream>

namespace kessel::threed
{
  void
  WallParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Wall");
    prm.declare_entry(
      "Wall model",
      "rigid",
      dealii::Patterns::Selection("rigid|cmm"),
      "rigid: no slip on the wall faces. cmm: the coupled "
      "momentum method (Figueroa et al. 2006), a thin "
      "linear-elastic membrane whose velocity is the fluid "
      "velocity at the wall (small displacements on the fixed "
      "fluid mesh; the wall's rims on the caps are held). The cap flows "
      "then differ from the inflow by the wall's volume rate.");
    prm.declare_entry("Young's modulus",
                      "7e6",
                      dealii::Patterns::Double(0.),
                      "E of the wall (dyn/cm^2; cmm only).");
    prm.declare_entry("Thickness",
                      "0.1",
                      dealii::Patterns::Double(0.),
                      "h of the wall (cm; cmm only).");
    prm.declare_entry("Poisson ratio",
                      "0.5",
                      dealii::Patterns::Double(0., 0.5),
                      "nu of the wall (dimensionless; cmm only).");
    prm.declare_entry("Density",
                      "1.0",
                      dealii::Patterns::Double(0.),
                      "rho_s of the wall (g/cm^3; cmm only).");
    prm.declare_entry("Tissue support",
                      "0",
                      dealii::Patterns::Double(0.),
                      "k_s of the surrounding tissue, a traction -k_s d on "
                      "the wall per unit displacement (dyn/cm^3; cmm only).");
    prm.declare_entry(
      "Prestress pressure",
      "0",
      dealii::Patterns::Double(),
      "p0: the pressure at which the wall has the mesh's shape (dyn/cm^2; "
      "cmm only). An image-based vessel is imaged loaded (e.g. at its "
      "diastolic pressure); with p0 the membrane is prestressed to hold p0 "
      "in that shape and deforms by p - p0 (an in-plane stress in "
      "equilibrium with p0; its geometric stiffness is neglected, as the "
      "small-strain membrane does). The 1D/0D models of a cmm run take p0 "
      "as their reference pressure.");
    prm.declare_entry(
      "Wall properties",
      "uniform",
      dealii::Patterns::Selection("uniform|per face|file"),
      "Where E and h vary (cmm only). uniform: Young's modulus and "
      "Thickness everywhere. per face: Face properties by wall face "
      "(the others uniform). file: the point arrays of Properties file, "
      "interpolated at the wall's nearest point of that surface. The "
      "1D/0D models of the run take E h at the wall nearest to each "
      "centreline sample. Poisson ratio, Density and Tissue support stay "
      "uniform.");
    prm.declare_entry("Face properties",
                      "",
                      dealii::Patterns::Anything(),
                      "per face: 'face: E h; face: E h' with the wall "
                      "face's name, E in dyn/cm^2 and h in cm, e.g. "
                      "'wall_aorta: 7e6 0.1; wall_right_iliac: 5e6 0.08'.");
    prm.declare_entry("Properties file",
                      "",
                      dealii::Patterns::Anything(),
                      "file: a .vtp surface of the wall (SimVascular's, "
                      "in the mesh's length unit, relative to the parameter "
                      "file) with point arrays of E (dyn/cm^2) and h (in "
                      "the mesh's length unit).");
    prm.declare_entry("Young's modulus array",
                      "Young_Mod",
                      dealii::Patterns::Anything(),
                      "file: the point array of E (dyn/cm^2).");
    prm.declare_entry("Thickness array",
                      "thickness",
                      dealii::Patterns::Anything(),
                      "file: the point array of h (the mesh's length "
                      "unit).");
    prm.leave_subsection();
  }



  void
  WallParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Wall");
    cmm                     = prm.get("Wall model") == "cmm";
    youngs_modulus          = prm.get_double("Young's modulus");
    thickness               = prm.get_double("Thickness");
    poisson_ratio           = prm.get_double("Poisson ratio");
    density                 = prm.get_double("Density");
    tissue_support          = prm.get_double("Tissue support");
    prestress               = prm.get_double("Prestress pressure");
    const std::string where = prm.get("Wall properties");
    properties              = where == "uniform"  ? Properties::uniform :
                              where == "per face" ? Properties::per_face :
                                                    Properties::file;
    properties_file         = prm.get("Properties file");
    modulus_array           = prm.get("Young's modulus array");
    thickness_array         = prm.get("Thickness array");
    face_properties.clear();
    for (const std::string &item :
         dealii::Utilities::split_string_list(prm.get("Face properties"), ';'))
      {
        const auto         colon = item.find(':');
        std::istringstream in(
          colon == std::string::npos ? "" : item.substr(colon + 1));
        double      E = 0., h = 0.;
        std::string rest;
        AssertThrow(colon != std::string::npos && (in >> E >> h) &&
                      !(in >> rest) && E > 0. && h > 0.,
                    dealii::ExcMessage("Wall/Face properties entry '" + item +
                                       "': expected 'face: E h' with E > 0 "
                                       "(dyn/cm^2) and h > 0 (cm)."));
        face_properties[dealii::Utilities::trim(item.substr(0, colon))] = {E,
                                                                           h};
      }
    prm.leave_subsection();
    AssertThrow(!cmm || properties != Properties::per_face ||
                  !face_properties.empty(),
                dealii::ExcMessage("Wall properties = per face needs Face "
                                   "properties."));
    AssertThrow(!cmm || properties != Properties::file ||
                  !properties_file.empty(),
                dealii::ExcMessage("Wall properties = file needs a "
                                   "Properties file."));
    AssertThrow(!cmm || (youngs_modulus > 0. && thickness > 0.),
                dealii::ExcMessage("Wall model = cmm needs a positive "
                                   "Young's modulus and Thickness."));
  }



  void
  WallParameters::resolve_file(const std::string &directory, const double unit)
  {
    if (!properties_file.empty())
      properties_file = base::resolve_path(properties_file, directory);
    cm_per_unit = unit;
  }



  void
  add_membrane_terms(const dealii::FEFaceValues<3>                &face_values,
                     const DofTable                               &dof,
                     const dealii::Vector<double>                 &displacement,
                     const dealii::Vector<double>                 &rate,
                     const WallParameters                         &wall,
                     const std::vector<std::pair<double, double>> &at_q,
                     const double                                  cm,
                     const double                                  cd,
                     dealii::FullMatrix<double>                   *matrix,
                     dealii::Vector<double>                       &cell_rhs)
  {
    const unsigned int nv = dof.size();
    AssertThrow(nv <= 8, dealii::ExcMessage("At most 8 nodes per cell."));
    AssertDimension(at_q.size(), face_values.n_quadrature_points);
    // Only the face's own nodes: the others' shape functions vanish on it
    // and their gradients' in-plane parts are round-off, so they add only
    // round-off entries (and a quarter of a tetrahedron's work).
    std::array<bool, 8> on_face{};
    for (unsigned int a = 0; a < nv; ++a)
      on_face[a] =
        face_values.get_fe().has_support_on_face(dof[a][0],
                                                 face_values.get_face_number());
    const double nu = wall.poisson_ratio;

    // B[a][c]: the strains of a unit displacement of node a in direction c.
    std::array<std::array<std::array<double, 5>, 3>, 8> B;
    std::array<double, 8>                               phi;
    for (unsigned int q = 0; q < face_values.n_quadrature_points; ++q)
      {
        const auto [E, h] = at_q[q];
        // Plane stress, and the shear correction of the transverse shears.
        const double                               lambda = E / (1. - nu * nu);
        const double                               mu     = 0.5 * E / (1. + nu);
        const std::array<std::array<double, 5>, 5> D      = {
               {{{lambda, lambda * nu, 0., 0., 0.}},
                {{lambda * nu, lambda, 0., 0., 0.}},
                {{0., 0., mu, 0., 0.}},
                {{0., 0., 0., 5. / 6. * mu, 0.}},
                {{0., 0., 0., 0., 5. / 6. * mu}}}};
        const double mass = wall.density * h * cm + wall.tissue_support * cd;
        const dealii::Tensor<1, 3> n = face_values.normal_vector(q);
        // Any orthonormal pair in the face: the material is isotropic in
        // its plane.
        dealii::Tensor<1, 3> e1;
        e1[std::abs(n[0]) < 0.9 ? 0 : 1] = 1.;
        e1 -= (e1 * n) * n;
        e1 /= e1.norm();
        const dealii::Tensor<1, 3> e2  = dealii::cross_product_3d(n, e1);
        const double               JxW = face_values.JxW(q);
        std::array<double, 5>      strain{};
        dealii::Tensor<1, 3>       d, u_t;
        for (unsigned int a = 0; a < nv; ++a)
          {
            phi[a] = 0.;
            B[a]   = {};
            if (!on_face[a])
              continue;
            phi[a]          = face_values.shape_value(dof[a][0], q);
            const auto   g  = face_values.shape_grad(dof[a][0], q);
            const double g1 = e1 * g, g2 = e2 * g;
            for (unsigned int c = 0; c < 3; ++c)
              {
                auto &b            = B[a][c];
                b                  = {{e1[c] * g1,
                                       e2[c] * g2,
                                       e1[c] * g2 + e2[c] * g1,
                                       n[c] * g1,
                                       n[c] * g2}};
                const double value = displacement(dof[a][c]);
                for (unsigned int s = 0; s < 5; ++s)
                  strain[s] += b[s] * value;
                d[c] += phi[a] * value;
                u_t[c] += phi[a] * rate(dof[a][c]);
              }
          }
        std::array<double, 5> stress{};
        for (unsigned int s = 0; s < 5; ++s)
          for (unsigned int t = 0; t < 5; ++t)
            stress[s] += h * D[s][t] * strain[t];
        // The prestress holds p0 in the reference shape.
        const dealii::Tensor<1, 3> force =
          wall.density * h * u_t + wall.tissue_support * d + wall.prestress * n;
        for (unsigned int a = 0; a < nv; ++a)
          for (unsigned int c = 0; c < 3 && on_face[a]; ++c)
            {
              double r = phi[a] * force[c];
              for (unsigned int s = 0; s < 5; ++s)
                r += B[a][c][s] * stress[s];
              cell_rhs(dof[a][c]) -= r * JxW;
            }
        if (matrix == nullptr)
          continue;
        for (unsigned int a = 0; a < nv; ++a)
          for (unsigned int c = 0; c < 3 && on_face[a]; ++c)
            {
              std::array<double, 5> DB{};
              for (unsigned int s = 0; s < 5; ++s)
                for (unsigned int t = 0; t < 5; ++t)
                  DB[s] += D[s][t] * B[a][c][t];
              for (unsigned int b = 0; b < nv; ++b)
                {
                  if (!on_face[b])
                    continue;
                  for (unsigned int e = 0; e < 3; ++e)
                    {
                      double k = 0.;
                      for (unsigned int s = 0; s < 5; ++s)
                        k += DB[s] * B[b][e][s];
                      (*matrix)(dof[a][c], dof[b][e]) += h * cd * k * JxW;
                    }
                  (*matrix)(dof[a][c], dof[b][c]) +=
                    mass * phi[a] * phi[b] * JxW;
                }
            }
      }
  }
} // namespace kessel::threed
