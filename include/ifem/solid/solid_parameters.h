/**
 * @file
 * The parameters of a Solid (its `Mesh`, `Output` and `Solid` subsections),
 * read once into a struct in the style of step-44's Parameters.
 */
#ifndef ifem_solid_solid_parameters_h
#define ifem_solid_solid_parameters_h

#include <ifem/base/mesh.h>
#include <ifem/base/time_stepping.h>
#include <ifem/solid/materials.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <deal.II/fe/component_mask.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  namespace solid
  {
    using namespace dealii;

    /**
     * Everything a Solid reads from its parameters. declare_parameters()
     * declares the subsections `Mesh`, `Output` and `Solid` at the current
     * level of the ParameterHandler (the top level of a `Problem type =
     * solid` file, or a solid's own subsection of an FSI file);
     * parse_parameters() reads and checks them from the same level. A caller
     * may change the struct before it constructs the Solid (e.g. the FSI
     * driver puts the solid's output into a folder of its own).
     */
    /**
     * A rigid motion of a mesh: rotated about its centroid c by #angles
     * (2d: angles[0] counter-clockwise; 3d: about x by angles[0], then
     * about y by angles[1], then about z by angles[2]; radians) and moved
     * so that c lands at #position. The FSI driver's copies of a solid
     * (doc/fsi.md) are placed with it.
     */
    template <int dim>
    struct Placement
    {
      Point<dim>            position;
      std::array<double, 3> angles = {{0., 0., 0.}};

      /** The rotation matrix of #angles. */
      Tensor<2, dim>
      rotation() const;

      /** The image of @p x for a mesh of centroid @p centroid. */
      Point<dim>
      map(const Point<dim> &centroid, const Point<dim> &x) const;

      /** Moves the vertices of @p tria (GridTools::transform). */
      void
      apply(Triangulation<dim> &tria) const;
    };

    /**
     * The volume centroid of @p tria with straight (Q1) cells, by Gauss
     * quadrature.
     */
    template <int dim>
    Point<dim>
    mesh_centroid(const Triangulation<dim> &tria);

    template <int dim>
    struct SolidParameters
    {
      /** One `|`-separated item `id : expressions [: mask]` of a list. */
      struct BoundaryItem
      {
        types::boundary_id id = 0;
        /** The ';'-separated muparser expressions of x, y, (z,) t. */
        std::string expressions;
        /** The components the item acts on (only Dirichlet items may set
            it); all by default. */
        ComponentMask mask;
      };

      /** A named reference point of `Solid/Monitor points`. */
      struct MonitorPoint
      {
        std::string name;
        Point<dim>  point;
      };

      MeshParameters     mesh;
      OutputParameters   output;
      MaterialParameters material;
      /** `Solid/Finite element degree`. */
      unsigned int degree = 1;
      /** `Solid/Density` rho_s (reference configuration). */
      double density = 1.;
      /**
       * The dim expressions of `Solid/Gravity`, `Solid/Initial
       * displacement` and `Solid/Initial velocity` (in 2d, the first two
       * of three given).
       */
      std::string gravity, initial_displacement, initial_velocity;
      /** `Solid/Mesh transformation`; empty: none. */
      std::string mesh_transformation;
      /**
       * A rigid placement applied after the mesh transformation; set by a
       * caller (the FSI driver's copies), not an entry. Empty: none.
       */
      std::vector<Placement<dim>> placement;
      /** `Solid/Dirichlet boundaries` (dim expressions and a mask). */
      std::vector<BoundaryItem> dirichlet;
      /** `Solid/Traction boundaries` (dim expressions: a dead load per
          unit reference area). */
      std::vector<BoundaryItem> traction;
      /** `Solid/Pressure boundaries` (one expression: a follower pressure
          on the deformed surface). */
      std::vector<BoundaryItem> pressure;
      /** `Solid/Monitor points`, in the order given. */
      std::vector<MonitorPoint> monitor_points;
      /**
       * `Solid/Enclosed volume boundaries`: the boundary ids of faces
       * that close a volume (a shell's inner surface: its cavity; an outer
       * surface: the volume inside it).
       */
      std::vector<types::boundary_id> enclosed_volume_boundaries;

      /** `Solid/Time integration`: static | newmark | generalized-alpha. */
      std::string  scheme            = "static";
      double       spectral_radius   = 1.;
      unsigned int load_steps        = 1;
      unsigned int max_step_halvings = 6;
      double       time_step         = 0.01;
      double       end_time          = 1.;
      double       beta              = 0.25;
      double       gamma             = 0.5;

      /** `Solid/Solver`. */
      unsigned int max_newton_iterations     = 20;
      double       newton_relative_tolerance = 1e-9;
      double       newton_absolute_tolerance = 1e-12;
      std::string  linear_solver             = "direct";
      std::string  direct_solver_type        = "Amesos_Klu";
      double       linear_tolerance          = 1e-10;

      /**
       * All entries of the ParameterHandler as they were parsed (the PRM
       * text deal.II writes), for the parameters.prm of a Solid built from
       * this struct.
       */
      std::string parameter_text;

      /** Declares the entries (mesh, output, material, loads, solver). */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads and checks every entry, including the expressions (they are
       * parsed once here to check them). Throws InputError naming the entry
       * at fault (`Solid/...`, relative to the current level).
       */
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * The entries that an FSI run does not use and that the parsed input
       * set to a value other than their default, as paths relative to the
       * solid's subsection (e.g. `Solid/Time integration/Scheme`). The FSI
       * driver moves a solid with the fluid and writes its output itself,
       * so it reads none of the entries of `Solid/Time integration`,
       * `Solid/Solver` and `Output` (the driver's `Output` subsection
       * decides), nor `Solid/Gravity` (`FSI/Gravity` acts on the solid) and
       * `Solid/Initial velocity` (the velocity is the fluid's). A value
       * counts as the default if it is the same number or the same text up
       * to white space; a ';'-list of expressions also if the missing
       * trailing items are zero.
       */
      std::vector<std::string>
      set_entries_unused_in_fsi() const;

    private:
      /** The entries of set_entries_unused_in_fsi() and their parsed text. */
      std::vector<std::pair<std::string, std::string>> fsi_unused_entries;
    };
  } // namespace solid
} // namespace ifem

#endif
