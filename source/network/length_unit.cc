#include <deal.II/base/exceptions.h>

#include <kessel/network/length_unit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace kessel::network
{
  LengthUnit::LengthUnit(const std::string &unit)
    : name(unit)
  {
    AssertThrow(unit == "cm" || unit == "mm" || unit == "m",
                dealii::ExcMessage("Length unit '" + unit +
                                   "': the geometry files' unit must be cm, "
                                   "mm or m."));
  }



  double
  LengthUnit::cm_per_unit() const
  {
    return name == "mm" ? 0.1 : name == "m" ? 100. : 1.;
  }



  bool
  LengthUnit::is_cm() const
  {
    return name == "cm";
  }



  namespace
  {
    /// x in cm for x in @p unit (see to_cm(Surface &, ...)).
    double
    convert(const double x, const LengthUnit &unit, const unsigned int power)
    {
      if (unit.name == "mm")
        return x / (power == 1 ? 10. : 100.);
      if (unit.name == "m")
        return x * (power == 1 ? 100. : 10000.);
      return x;
    }

    void
    convert(std::vector<dealii::Point<3>> &points, const LengthUnit &unit)
    {
      if (!unit.is_cm())
        for (auto &p : points)
          for (unsigned int d = 0; d < 3; ++d)
            p[d] = convert(p[d], unit, 1);
    }
  } // namespace



  void
  to_cm(Surface &surface, const LengthUnit &unit)
  {
    convert(surface.points, unit);
  }



  void
  to_cm(VolumeMesh &mesh, const LengthUnit &unit)
  {
    convert(mesh.points, unit);
  }



  void
  to_cm(Centerline &centerline, const LengthUnit &unit)
  {
    if (unit.is_cm())
      return;
    for (auto &b : centerline.branches)
      {
        convert(b.points, unit);
        for (auto *v :
             {&b.arc_length, &b.distance_from_inlet, &b.path, &b.radius})
          for (double &x : *v)
            x = convert(x, unit, 1);
        for (double &a : b.area)
          a = convert(a, unit, 2);
      }
  }



  void
  from_cm(Centerline &centerline, const LengthUnit &unit)
  {
    if (unit.is_cm())
      return;
    // mm: times 10 (exact), m: divided by 100.
    auto scale = [&](const double x, const int power) {
      return unit.name == "mm" ? x * std::pow(10., power) :
                                 x / std::pow(100., power);
    };
    for (auto &b : centerline.branches)
      {
        for (auto &p : b.points)
          for (unsigned int d = 0; d < 3; ++d)
            p[d] = scale(p[d], 1);
        for (auto *v :
             {&b.arc_length, &b.distance_from_inlet, &b.path, &b.radius})
          for (double &x : *v)
            x = scale(x, 1);
        for (double &a : b.area)
          a = scale(a, 2);
      }
  }



  namespace
  {
    /// Diagonal of the bounding box of @p points (cm).
    double
    diagonal(const std::vector<dealii::Point<3>> &points)
    {
      dealii::Point<3> low = points.front(), high = points.front();
      for (const auto &p : points)
        for (unsigned int d = 0; d < 3; ++d)
          {
            low[d]  = std::min(low[d], p[d]);
            high[d] = std::max(high[d], p[d]);
          }
      return low.distance(high);
    }
  } // namespace



  std::string
  length_unit_warning(const double       radius,
                      const double       size,
                      const LengthUnit  &unit,
                      const std::string &what)
  {
    const auto plausible = [](const double r, const double l) {
      return r >= 0.02 && r <= 3. && l >= 0.2 && l <= 200.;
    };
    if (plausible(radius, size))
      return "";
    for (const std::string other : {"mm", "cm", "m"})
      {
        if (other == unit.name)
          continue;
        // The same numbers read in the other unit.
        const double f = LengthUnit(other).cm_per_unit() / unit.cm_per_unit();
        if (plausible(radius * f, size * f))
          {
            std::ostringstream m;
            m.precision(3);
            m << "Warning: " << what << " read in " << unit.name
              << " has a largest radius of " << radius << " cm and a size of "
              << size << " cm, implausible for a vessel model; in " << other
              << " it would be " << radius * f << " cm and " << size * f
              << " cm (set Length unit = " << other << ").";
            return m.str();
          }
      }
    return "";
  }



  std::string
  length_unit_warning(const Surface     &surface,
                      const LengthUnit  &unit,
                      const std::string &what)
  {
    double radius = 0.;
    for (const auto &[id, g] : surface.face_geometry())
      if (surface.faces.count(id) != 0 &&
          surface.faces.at(id).type == FaceType::cap)
        radius = std::max(radius, std::sqrt(g.area / M_PI));
    if (radius == 0. || surface.points.empty())
      return "";
    return length_unit_warning(radius, diagonal(surface.points), unit, what);
  }



  std::string
  length_unit_warning(const Centerline  &centerline,
                      const LengthUnit  &unit,
                      const std::string &what)
  {
    double                        radius = 0.;
    std::vector<dealii::Point<3>> points;
    for (const auto &b : centerline.branches)
      {
        for (const double r : b.radius)
          radius = std::max(radius, r);
        points.insert(points.end(), b.points.begin(), b.points.end());
      }
    if (radius == 0. || points.empty())
      return "";
    return length_unit_warning(radius, diagonal(points), unit, what);
  }
} // namespace kessel::network
