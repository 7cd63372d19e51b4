/**
 * @file
 * Copies of one solid (doc/fsi.md): the subsection `Copies` of a solid's
 * subsection places copies of its mesh by a list of positions and angles
 * or by a random packing to a volume fraction; the driver makes each copy
 * a solid `NAME_k` of its own.
 */
#ifndef ifem_fsi_copies_h
#define ifem_fsi_copies_h

#include <ifem/solid/solid_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <array>
#include <string>
#include <vector>

namespace ifem
{
  namespace fsi
  {
    using namespace dealii;

    /**
     * The entries of `NAME/Copies`, parsed once. Either #positions (with
     * #angles) or #fraction > 0 (a random packing) asks for copies;
     * neither leaves the solid a single solid.
     */
    template <int dim>
    struct CopiesParameters
    {
      /** `Positions`: the centroids of the copies. */
      std::vector<Point<dim>> positions;
      /** `Angles`: per position (2d: one, 3d: three); zero if not given. */
      std::vector<std::array<double, 3>> angles;
      /** `Packing fraction`: the volume fraction of the packing box. */
      double fraction = 0;
      /** `Packing box` (lower, upper corner); empty: the fluid's box. */
      std::vector<Point<dim>> box;
      /** `Packing margin`: added to the sum of two bounding radii. */
      double margin = 0;
      /** `Packing overlap`: the test of two copies against each other. */
      enum class Overlap
      {
        /** Bounding circles (spheres) plus the margin. */
        bounding,
        /** The shapes themselves, their boundary vertices the margin apart. */
        shape
      };
      /** `Packing overlap`. */
      Overlap overlap = Overlap::bounding;
      /** `Packing attempts`: draws per copy before giving up. */
      unsigned int attempts = 1000;
      /** `Random rotation`: draw the copies' angles too. */
      bool random_rotation = true;
      /** `Seed` of std::mt19937_64. */
      unsigned int seed = 1;
      /** `Statistics per cell`: the solid columns of every copy. */
      bool per_cell_statistics = false;
      /** `Cluster distance`; 0: the smallest cell diameter of the mesh. */
      double cluster_distance = 0;

      /** Declares the subsection `Copies` at the current level. */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads `Copies` at the current level (the solid's subsection);
       * InputError naming `@p solid/Copies/entry`, also for an entry a
       * scene without copies or without packing would not use.
       */
      void
      parse_parameters(ParameterHandler &prm, const std::string &solid);

      /** Whether the subsection places copies. */
      bool
      active() const
      {
        return !positions.empty() || fraction > 0;
      }
    };

    /**
     * The placements of the copies of the mesh @p shape (the solid's mesh
     * as given, serial) inside the fluid domain @p fluid (its coarse mesh,
     * serial; Q1 cells). A list: InputError naming `@p solid/Copies/
     * Positions` if two copies overlap (a boundary vertex of one lies in
     * the other) or a copy is not inside the fluid domain. A packing:
     * copies drawn one after the other, position uniform in the packing
     * box and angles uniform in [0, 2 pi), each rejected if it is too
     * close to a placed one (Overlap::bounding: its bounding circle or
     * sphere about the centroid, plus the margin, meets the other's;
     * Overlap::shape: a boundary vertex of one lies in the other, or two
     * boundary vertices are closer than the margin) or the copy is not
     * inside both the box and the fluid domain,
     * until ceil(fraction |box| / |shape|) copies are placed (InputError
     * after `attempts` draws per copy). Everything is drawn in the same order
     * on every rank from the seed: the same copies on any rank count.
     */
    template <int dim>
    std::vector<solid::Placement<dim>>
    place_copies(const CopiesParameters<dim> &params,
                 const Triangulation<dim>    &shape,
                 const Triangulation<dim>    &fluid,
                 const std::string           &solid);
  } // namespace fsi
} // namespace ifem

#endif
