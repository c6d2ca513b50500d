#include <deal.II/base/exceptions.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/rtree.h>

#include <kessel/threed/inflow.h>

#include <cmath>
#include <map>

namespace kessel::threed
{
  namespace bgi = boost::geometry::index;

  FlowWaveform::FlowWaveform(const base::TimeSeries &flow,
                             const bool              fourier,
                             const unsigned int      n_modes)
    : table(flow)
    , fourier(fourier && !flow.is_constant())
  {
    if (flow.is_constant())
      {
        coefficients = {flow.value(0.)};
        return;
      }
    const unsigned int samples = 1024;
    const double       T       = flow.period();
    const double       t0      = flow.times().front();
    coefficients.assign(n_modes + 1, 0.);
    for (unsigned int j = 0; j < samples; ++j)
      {
        const double t = t0 + T * j / samples;
        const double q = flow.value(t);
        for (unsigned int n = 0; n <= n_modes; ++n)
          coefficients[n] += q * std::polar(1., -2. * M_PI * n * (t - t0) / T);
      }
    for (unsigned int n = 0; n <= n_modes; ++n)
      coefficients[n] *=
        (n == 0 ? 1. : 2.) / samples * std::polar(1., 2. * M_PI * n * t0 / T);
  }



  double
  FlowWaveform::value(const double t) const
  {
    if (!fourier)
      return table.value(t);
    double q = 0.;
    for (unsigned int n = 0; n < coefficients.size(); ++n)
      q += std::real(coefficients[n] * std::polar(1., n * omega() * t));
    return q;
  }



  const std::vector<std::complex<double>> &
  FlowWaveform::modes() const
  {
    return coefficients;
  }



  double
  FlowWaveform::omega() const
  {
    return table.is_constant() ? 0. : 2. * M_PI / table.period();
  }



  ProfileType
  profile_type_from_name(const std::string &name)
  {
    if (name == "parabolic")
      return ProfileType::parabolic;
    if (name == "plug")
      return ProfileType::plug;
    if (name == "womersley")
      return ProfileType::womersley;
    AssertThrow(false,
                dealii::ExcMessage("Unknown inflow profile '" + name +
                                   "' (parabolic, plug or womersley)."));
    return ProfileType::parabolic;
  }



  struct InflowProfile::Index
  {
    bgi::rtree<std::pair<dealii::Point<3>, unsigned int>, bgi::linear<16>> tree;
  };



  namespace
  {
    using Triangle = std::array<unsigned int, 3>;

    /// Unit-flux shape of (i omega rho - mu lap) phi = 1, phi = 0 on the rim,
    /// by P1 on the cap triangles (real 2x2 block form of the complex
    /// system, solved by UMFPACK).
    std::vector<std::complex<double>>
    solve_shape(const std::vector<dealii::Point<3>> &x,
                const std::vector<Triangle>         &triangles,
                const std::vector<bool>             &rim,
                const double                         omega_rho,
                const double                         mu)
    {
      const unsigned int             n       = x.size();
      const bool                     complex = omega_rho != 0.;
      const unsigned int             size    = complex ? 2 * n : n;
      dealii::DynamicSparsityPattern dsp(size, size);
      for (const auto &t : triangles)
        for (const unsigned int a : t)
          for (const unsigned int b : t)
            for (unsigned int r = 0; r < (complex ? 2u : 1u); ++r)
              for (unsigned int c = 0; c < (complex ? 2u : 1u); ++c)
                dsp.add(a + r * n, b + c * n);
      for (unsigned int i = 0; i < size; ++i)
        dsp.add(i, i);
      dealii::SparsityPattern sp;
      sp.copy_from(dsp);
      dealii::SparseMatrix<double> matrix(sp);
      dealii::Vector<double>       rhs(size), solution(size);
      for (const auto &t : triangles)
        {
          std::array<dealii::Tensor<1, 3>, 3> e;
          for (unsigned int i = 0; i < 3; ++i)
            e[i] = x[t[(i + 2) % 3]] - x[t[(i + 1) % 3]];
          const double area =
            0.5 * dealii::cross_product_3d(e[2], -e[1]).norm();
          for (unsigned int i = 0; i < 3; ++i)
            {
              rhs(t[i]) += area / 3.;
              for (unsigned int j = 0; j < 3; ++j)
                {
                  const double k = mu * (e[i] * e[j]) / (4. * area);
                  const double m = omega_rho * area / 12. * (i == j ? 2. : 1.);
                  matrix.add(t[i], t[j], k);
                  if (complex)
                    {
                      matrix.add(t[i] + n, t[j] + n, k);
                      matrix.add(t[i], t[j] + n, -m);
                      matrix.add(t[i] + n, t[j], m);
                    }
                }
            }
        }
      // Rim: phi = 0 (identity rows; UMFPACK needs no symmetry).
      for (unsigned int v = 0; v < n; ++v)
        if (rim[v])
          for (unsigned int r = 0; r < (complex ? 2u : 1u); ++r)
            {
              const unsigned int i = v + r * n;
              for (auto it = matrix.begin(i); it != matrix.end(i); ++it)
                it->value() = 0.;
              matrix.set(i, i, 1.);
              rhs(i) = 0.;
            }
      dealii::SparseDirectUMFPACK direct;
      direct.initialize(matrix);
      direct.vmult(solution, rhs);
      std::vector<std::complex<double>> phi(n);
      for (unsigned int v = 0; v < n; ++v)
        phi[v] = {solution(v), complex ? solution(v + n) : 0.};
      return phi;
    }
  } // namespace



  InflowProfile::InflowProfile(const network::VolumeMesh &mesh,
                               const unsigned int         face_id,
                               const ProfileType          type,
                               const FlowWaveform        &flow,
                               const double               density,
                               const double               viscosity,
                               const unsigned int         n_components)
    : dealii::Function<3>(n_components)
    , index(std::make_unique<Index>())
    , type(type)
    , waveform(flow)
  {
    // The cap's faces in local vertex numbering.
    const unsigned int                     nv = mesh.vertices_per_face;
    std::map<unsigned int, unsigned int>   local;
    std::vector<std::vector<unsigned int>> faces;
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      if (mesh.boundary_face_id[f] == face_id)
        {
          std::vector<unsigned int> face(nv);
          for (unsigned int i = 0; i < nv; ++i)
            {
              const unsigned int g   = mesh.boundary_faces[nv * f + i];
              const auto [it, added] = local.emplace(g, local.size());
              if (added)
                vertices.push_back(mesh.points[g]);
              face[i] = it->second;
            }
          faces.push_back(face);
        }
    AssertThrow(!faces.empty(),
                dealii::ExcMessage("The inlet face id " +
                                   std::to_string(face_id) +
                                   " has no boundary faces in the mesh."));
    // Triangles (quadrilaterals in deal.II order 0 1 3 2 split along 0-3),
    // oriented like the first one.
    std::vector<Triangle> triangles;
    for (const auto &f : faces)
      if (nv == 3)
        triangles.push_back({{f[0], f[1], f[2]}});
      else
        {
          triangles.push_back({{f[0], f[1], f[3]}});
          triangles.push_back({{f[0], f[3], f[2]}});
        }
    const auto normal_of = [&](const Triangle &t) {
      return dealii::cross_product_3d(vertices[t[1]] - vertices[t[0]],
                                      vertices[t[2]] - vertices[t[0]]);
    };
    const dealii::Tensor<1, 3> reference = normal_of(triangles.front());
    for (auto &t : triangles)
      if (normal_of(t) * reference < 0.)
        std::swap(t[1], t[2]);
    for (const auto &t : triangles)
      {
        mean_normal += 0.5 * normal_of(t);
        cap_area += 0.5 * normal_of(t).norm();
      }
    mean_normal /= mean_normal.norm();

    // Rim vertices: on edges that belong to one triangle only.
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> edges;
    for (const auto &t : triangles)
      for (unsigned int i = 0; i < 3; ++i)
        ++edges[std::minmax(t[i], t[(i + 1) % 3])];
    std::vector<bool> rim(vertices.size(), false);
    for (const auto &[e, count] : edges)
      if (count == 1)
        rim[e.first] = rim[e.second] = true;

    // Flux of a vertex field through the discrete cap: exact for P1 on
    // triangles, 2x2 Gauss on bilinear quadrilaterals (the solver's faces).
    const auto flux = [&](const std::vector<std::complex<double>> &phi) {
      std::complex<double> q = 0.;
      if (nv == 3)
        for (const auto &t : triangles)
          q += (phi[t[0]] + phi[t[1]] + phi[t[2]]) / 3. *
               (0.5 * normal_of(t) * mean_normal);
      else
        for (const auto &f : faces)
          for (const double s :
               {0.5 - 0.5 / std::sqrt(3.), 0.5 + 0.5 / std::sqrt(3.)})
            for (const double r :
                 {0.5 - 0.5 / std::sqrt(3.), 0.5 + 0.5 / std::sqrt(3.)})
              {
                const double               w[4] = {(1 - s) * (1 - r),
                                                   s * (1 - r),
                                                   (1 - s) * r,
                                                   s * r};
                const dealii::Tensor<1, 3> xs =
                  (1 - r) * (vertices[f[1]] - vertices[f[0]]) +
                  r * (vertices[f[3]] - vertices[f[2]]);
                const dealii::Tensor<1, 3> xr =
                  (1 - s) * (vertices[f[2]] - vertices[f[0]]) +
                  s * (vertices[f[3]] - vertices[f[1]]);
                std::complex<double> value = 0.;
                for (unsigned int i = 0; i < 4; ++i)
                  value += w[i] * phi[f[i]];
                q += 0.25 * value *
                     std::abs(dealii::cross_product_3d(xs, xr) * mean_normal);
              }
      return q;
    };

    const unsigned int n_modes =
      type == ProfileType::womersley ? waveform.modes().size() : 1;
    for (unsigned int n = 0; n < n_modes; ++n)
      {
        std::vector<std::complex<double>> phi;
        if (type == ProfileType::plug)
          for (unsigned int v = 0; v < vertices.size(); ++v)
            phi.emplace_back(rim[v] ? 0. : 1.);
        else
          phi = solve_shape(vertices,
                            triangles,
                            rim,
                            n * waveform.omega() * density,
                            type == ProfileType::womersley ? viscosity : 1.);
        const std::complex<double> q = flux(phi);
        AssertThrow(std::abs(q) > 0.,
                    dealii::ExcMessage("The inlet cap has no interior "
                                       "vertices: refine the mesh."));
        for (auto &p : phi)
          p /= q;
        shapes.push_back(phi);
      }

    double h = 0.;
    for (const auto &[e, count] : edges)
      h = std::max(h, (vertices[e.first] - vertices[e.second]).norm());
    tolerance = 1e-6 * h;
    for (unsigned int v = 0; v < vertices.size(); ++v)
      index->tree.insert({vertices[v], v});
  }



  InflowProfile::~InflowProfile() = default;



  void
  InflowProfile::set_outward_normal(const dealii::Tensor<1, 3> &outward)
  {
    if (outward * mean_normal < 0.)
      mean_normal = -mean_normal;
  }



  double
  InflowProfile::value(const dealii::Point<3> &p,
                       const unsigned int      component) const
  {
    if (component >= 3)
      return 0.;
    std::vector<std::pair<dealii::Point<3>, unsigned int>> nearest;
    index->tree.query(bgi::nearest(p, 1), std::back_inserter(nearest));
    AssertThrow(!nearest.empty() && nearest[0].first.distance(p) <= tolerance,
                dealii::ExcMessage("The inflow profile was evaluated away "
                                   "from the inlet cap's vertices."));
    const unsigned int v = nearest[0].second;
    const double       t = get_time();
    double             u = 0.;
    if (type == ProfileType::womersley)
      for (unsigned int n = 0; n < shapes.size(); ++n)
        u += std::real(waveform.modes()[n] *
                       std::polar(1., n * waveform.omega() * t) * shapes[n][v]);
    else
      u = waveform.value(t) * std::real(shapes[0][v]);
    return u * mean_normal[component];
  }



  double
  InflowProfile::flow(const double t) const
  {
    return waveform.value(t);
  }



  const dealii::Tensor<1, 3> &
  InflowProfile::normal() const
  {
    return mean_normal;
  }



  double
  InflowProfile::area() const
  {
    return cap_area;
  }
} // namespace kessel::threed
