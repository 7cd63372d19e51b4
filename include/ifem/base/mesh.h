/**
 * @file
 * Meshes from the .prm: a deal.II GridGenerator function by name and
 * arguments, or a gmsh .msh file; then global and local refinement.
 */
#ifndef ifem_base_mesh_h
#define ifem_base_mesh_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * The entries of a `Mesh` subsection:
   * - `Grid generator`: `dfg_3d_channel` (3d only, dfg_3d_channel()),
   *   `turek_hron_channel` (2d only, turek_hron_channel()), `evans_fung`
   *   (evans_fung()), `contraction` and `crescent` (2d only, contraction()
   *   and crescent() of ifem/base/vessel.h), `capillary` (3d only,
   *   capillary() there), `electrode_box` (a box with
   *   electrode patches on its boundary, source/base/electrode_box.h), or
   *   a GridGenerator function name (as
   *   GridGenerator::generate_from_name_and_arguments() knows them, e.g.
   *   `hyper_rectangle`, `subdivided_hyper_rectangle`, `channel_with_cylinder`)
   *   or `file` to read `Mesh file`;
   * - `Grid arguments`: its arguments, `;`-separated (deal.II's syntax);
   * - `Mesh file`: a gmsh .msh file (relative paths are relative to the
   *   .prm's folder if not found from the working directory);
   * - `Global refinements`;
   * - `Local refinement boxes`: `x0,y0[,z0] : x1,y1[,z1] : n` items,
   *   `;`-separated: cells whose centre lies in the box are refined n more
   *   times.
   * - `Colorize boundaries`: for hyper_rectangle-like generators whose
   *   arguments include a colorize flag, this is already part of the
   *   arguments; listed here for the meshes read from files it has no
   *   effect.
   */
  struct MeshParameters
  {
    std::string  grid_generator = "hyper_cube";
    std::string  grid_arguments = "0 : 1 : true";
    std::string  mesh_file;
    unsigned int global_refinements = 0;

    struct Box
    {
      std::vector<double> lower, upper;
      unsigned int        levels;
    };
    std::vector<Box> local_refinement_boxes;

    static void
    declare_parameters(ParameterHandler  &prm,
                       const std::string &default_generator   = "hyper_cube",
                       const std::string &default_arguments   = "0 : 1 : true",
                       const unsigned int default_refinements = 0);

    /**
     * Reads the entries; throws InputError if the mesh file is named but
     * does not exist, or a box is malformed. A relative `Mesh file` not
     * found from the working directory is tried in @p base_directory, or
     * if that is empty in ifem::input_directory() (the folder of the
     * .prm being run).
     */
    void
    parse_parameters(ParameterHandler  &prm,
                     const std::string &base_directory = "");
  };

  /**
   * Creates the coarse mesh of @p params in @p tria and refines it. Throws
   * InputError naming the generator and arguments if deal.II rejects them.
   */
  template <int dim>
  void
  create_mesh(Triangulation<dim> &tria, const MeshParameters &params);

  /**
   * The DFG 3D benchmark channel (Schaefer & Turek 1996, 3D-1Z/2Z/3Z): the
   * box [0, 2.5] x [0, 0.41] x [0, 0.41] around a cylinder of diameter 0.1
   * along z with its axis through (0.5, 0.2). deal.II's 2d
   * channel_with_cylinder (arguments @p shell_region_width, @p n_shells,
   * @p skewness as there) moved by 0.3 in x, merged with an inlet block
   * [0, 0.3] x [0, 0.41] and extruded to 4 layers in z; manifold 0 is the
   * cylinder (CylindricalManifold), 1 the transfinite interpolation around
   * it. Boundary ids: 0 inflow x = 0, 1 outflow x = 2.5, 2 cylinder, 3 the
   * four walls. `Grid generator = dfg_3d_channel`, `Grid arguments =
   * 0.03 : 2 : 2.0` (the defaults if empty).
   */
  void
  dfg_3d_channel(Triangulation<3>  &tria,
                 const double       shell_region_width = 0.03,
                 const unsigned int n_shells           = 2,
                 const double       skewness           = 2.0);

  /**
   * The Turek-Hron FSI channel [0, 2.5] x [0, 0.41] around a cylinder of
   * diameter 0.1 centred at (0.2, 0.2) (Turek & Hron 2006): deal.II's
   * channel_with_cylinder (the DFG channel, 2.2 long; arguments
   * @p shell_region_width, @p n_shells, @p skewness as there) merged with
   * an outlet block [2.2, 2.5] x [0, 0.41] that shares its vertices on
   * x = 2.2 and has cells of the channel's outflow width. Manifold 0 is the
   * cylinder (PolarManifold), 1 the transfinite interpolation around it.
   * Boundary ids: 0 inflow x = 0, 1 outflow x = 2.5, 2 cylinder, 3 walls.
   * `Grid generator = turek_hron_channel`, `Grid arguments = 0.03 : 2 :
   * 2.0` (the defaults if empty).
   */
  void
  turek_hron_channel(Triangulation<2>  &tria,
                     const double       shell_region_width = 0.03,
                     const unsigned int n_shells           = 2,
                     const double       skewness           = 2.0);

  /**
   * The Evans-Fung red blood cell (Evans & Fung, Microvasc. Res. 4 (1972)
   * 335): the biconcave body 4 z^2 / R^2 = (1 - rho^2) (C0 + C1 rho^2 +
   * C2 rho^4)^2, rho = r / R, with its axis along the last coordinate,
   * centred at @p centre; in 2d its cross-section through the axis (z is
   * y), in 3d the surface of revolution. The unit ball of
   * GridGenerator::hyper_ball is mapped by (a, b) -> (R a, R/2 b f(a^2))
   * in 2d and (a, b, c) -> (R a, R b, R/2 c f(a^2 + b^2)) in 3d, f(s) = C0
   * + C1 s + C2 s^2, which takes the ball's boundary onto the shape (f > 0
   * on [0, 1] is required). The boundary (manifold 0) is the image of the
   * ball's SphericalManifold, so every refinement puts the new boundary
   * vertices on the shape; the cells (manifold 1) are a
   * TransfiniteInterpolationManifold. Boundary id 0. `Grid generator =
   * evans_fung`, `Grid arguments = centre : R : C0, C1, C2` (trailing
   * parts may be left out; defaults: the origin, 3.91, 0.2072, 2.0026,
   * -1.1228, in um: Evans & Fung's mean cell).
   */
  template <int dim>
  void
  evans_fung(Triangulation<dim> &tria,
             const Point<dim>   &centre = Point<dim>(),
             const double        R      = 3.91,
             const double        C0     = 0.2072,
             const double        C1     = 2.0026,
             const double        C2     = -1.1228);

  /**
   * evans_fung() with the `Grid arguments` text @p arguments (`centre : R :
   * C0, C1, C2`, trailing parts optional); an InputError naming
   * `Mesh/Grid arguments` if it cannot be read or f(s) = C0 + C1 s + C2 s^2
   * is not positive on [0, 1].
   */
  template <int dim>
  void
  evans_fung_from_arguments(Triangulation<dim> &tria,
                            const std::string  &arguments);

  /**
   * The half-thickness (R/2) sqrt(1 - rho^2) (C0 + C1 rho^2 + C2 rho^4) of
   * the Evans-Fung cell at the distance r = rho R from its axis (0 for
   * r >= R).
   */
  double
  evans_fung_half_thickness(const double r,
                            const double R  = 3.91,
                            const double C0 = 0.2072,
                            const double C1 = 2.0026,
                            const double C2 = -1.1228);

  /** The folder of @p filename ("" if it has none), with a trailing '/'. */
  std::string
  directory_of(const std::string &filename);
} // namespace ifem

#endif
