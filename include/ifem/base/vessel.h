/**
 * @file
 * The meshes of the vessel scenes: a channel with a smooth contraction
 * (2d, `Grid generator = contraction`), a round capillary with a throat
 * (3d, `Grid generator = capillary`) and a crescent, the cross-section of
 * a sickle cell (2d, `Grid generator = crescent`). See doc/blood.md.
 */
#ifndef ifem_base_vessel_h
#define ifem_base_vessel_h

#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  /** The wall of contraction(): its width as a function of x. */
  struct ContractionShape
  {
    /** Channel length (x in [0, length]) and width (y in [-W/2, W/2]). */
    double length = 60, width = 12;
    /** The width w < W of the throat x in [throat_start, throat_end]. */
    double throat_width = 3, throat_start = 28, throat_end = 32;
    /** The length of each of the two tapers next to the throat. */
    double taper = 6;

    /**
     * The width at x: W up to throat_start - taper, w in the throat, W
     * from throat_end + taper on, and in between the cosine blend
     * W - (W - w) (1 - cos(pi s)) / 2, s the fraction of the taper passed
     * (the wall and its slope continuous).
     */
    double
    width_at(const double x) const;

    /** The area int_0^L width_at(x) dx = W L - (W - w) (throat + taper). */
    double
    area() const;
  };

  /**
   * The 2d channel of @p shape with @p nx x @p ny coarse cells: the
   * rectangle [0, L] x [-W/2, W/2] subdivided evenly and mapped by (x, y)
   * -> (x, y width_at(x) / W), with that map as manifold 0 of every cell
   * and face, so that refinement keeps the walls on y = +-width_at(x) / 2.
   * Boundary ids: 0 the inlet x = 0, 1 the outlet x = L, 2 the lower and 3
   * the upper wall. `Grid generator = contraction`, `Grid arguments =
   * L, W : w : throat start, throat end, taper : nx, ny`.
   */
  void
  contraction(Triangulation<2>       &tria,
              const ContractionShape &shape,
              const unsigned int      nx,
              const unsigned int      ny);

  /** The shape of crescent(). */
  struct CrescentShape
  {
    /** The mid-point of the crescent's mid-line (the arc of radius R). */
    Point<2> centre;
    /** The mid-line's radius R and the crescent's thickness t < 2 R. */
    double radius = 4, thickness = 1.5;
    /** The half opening angle theta_0 <= pi of the arc. */
    double half_angle = 1.1357;

    /** The area 2 theta_0 R t. */
    double
    area() const
    {
      return 2 * half_angle * radius * thickness;
    }
  };

  /**
   * The crescent of @p shape: the annular sector R - t/2 <= r <= R + t/2,
   * |theta| <= theta_0 about the point O = centre - (0, R), theta measured
   * from the +y axis (the convex side up, the ends cut along radii), meshed
   * as an (n, 1) subdivision in (theta, r), n the arc's length over t
   * rounded (square coarse cells), with O's polar chart as manifold 0 of
   * every cell and face. Boundary id 0. `Grid generator = crescent`, `Grid
   * arguments = centre : R, t : theta_0`.
   */
  void
  crescent(Triangulation<2> &tria, const CrescentShape &shape);

  /**
   * The 3d capillary of @p shape: a round tube along x, x in [0, L], whose
   * diameter is width_at(x) (W outside the narrowing, w in the throat).
   * deal.II's subdivided_cylinder (a five-cell disc extruded in @p nx
   * cells) moved to x in [0, L] and mapped by (x, y, z) -> (x, (y, z)
   * width_at(x) / W). Manifold 0, on the wall faces and edges, is the
   * chart (x, r, theta) -> (x, r width_at(x) / W cos theta, r width_at(x)
   * / W sin theta), so refinement keeps the wall on the tube; the cells
   * are a TransfiniteInterpolationManifold (1). Boundary ids: 0 the inlet
   * x = 0, 1 the outlet x = L, 2 the wall. `Grid generator = capillary`,
   * `Grid arguments = L, W : w : throat start, throat end, taper : nx`
   * (W, w: diameters).
   */
  void
  capillary(Triangulation<3>       &tria,
            const ContractionShape &shape,
            const unsigned int      nx);
  /** capillary() with the `Grid arguments` text @p arguments; an
      InputError naming `Mesh/Grid arguments` if it cannot be read or
      describes no capillary. */
  void
  capillary_from_arguments(Triangulation<3>  &tria,
                           const std::string &arguments);
  /**
   * contraction() or crescent() (@p name) with the `Grid arguments` text
   * @p arguments; an InputError naming `Mesh/Grid arguments` if it cannot
   * be read or describes no such shape.
   */
  void
  vessel_mesh_from_arguments(Triangulation<2>  &tria,
                             const std::string &name,
                             const std::string &arguments);
} // namespace ifem

#endif
