/**
 * @file
 * Pseudo-periodic re-entry of a solid (the paper's platelets, Sec. 3.5): a
 * solid that leaves the fluid through a chosen boundary is translated to
 * the opposite one, at the mirrored position or at a seeded random
 * transverse position that overlaps no other solid.
 */
#ifndef ifem_fsi_re_entry_h
#define ifem_fsi_re_entry_h

#include <ifem/base/periodic_box.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <iosfwd>
#include <random>
#include <string>
#include <vector>

namespace ifem
{
  namespace fsi
  {
    using namespace dealii;

    /**
     * Subsection `Re-entry` of a solid's subsection:
     * - `Boundary id`: the fluid boundary the solid re-enters from (-1:
     *   none); a face x_d = const of the fluid's bounding box;
     * - `Position`: `mirrored` (the same transverse coordinates) or
     *   `random` (uniform over the transverse extent in which the solid
     *   fits, redrawn while its bounding box, grown by `Clearance`, meets
     *   another solid's);
     * - `Seed`: of the random positions (std::mt19937_64, the same draws on
     *   every rank; the state goes into the checkpoint);
     * - `Clearance`: the gap to the other solids' bounding boxes;
     * - `Margin`: along a direction that is not periodic, the solid
     *   re-enters when its bounding box comes within `Margin` of the
     *   boundary and is placed `Margin` from the opposite one (it must
     *   exceed the distance a node moves in one step).
     * The entries but `Boundary id` are refused without a boundary, `Seed`
     * with `mirrored`.
     */
    struct ReEntryParameters
    {
      int          boundary_id = -1;
      bool         random      = false;
      unsigned int seed        = 0;
      double       clearance   = 0;
      double       margin      = 0;

      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads the subsection (entered by the caller); InputError naming
       * `Re-entry/<entry>`.
       */
      void
      parse_parameters(ParameterHandler &prm);

      bool
      active() const
      {
        return boundary_id >= 0;
      }
    };

    /**
     * The re-entry rule of one solid on a fluid mesh.
     *
     * Along a periodic direction the fluid continues through the boundary,
     * and the solid may straddle it; it re-enters when the centre of its
     * bounding box has crossed the boundary, translated by one period
     * (mirrored: the coupling and the interaction terms, which see the
     * periodic images, do not notice). Along a direction that is not
     * periodic it re-enters before it leaves (`Margin`).
     */
    template <int dim>
    class ReEntry
    {
    public:
      /**
       * Finds the plane of `Boundary id` on @p tria (InputError naming
       * `<solid>/Re-entry/Boundary id` if it is not a face of the bounding
       * box). Collective.
       */
      ReEntry(const ReEntryParameters  &parameters,
              const std::string        &solid,
              const Triangulation<dim> &tria,
              const PeriodicBox<dim>   &box);

      /**
       * The translation that brings the solid with nodes @p x back in, or
       * zero if it has not left (or the mirrored place is not free: it
       * waits). @p others are the other solids' bounding boxes. Draws
       * random numbers in random mode: call once per accepted step, on
       * every rank. SolverFailure if no free place is found in 1000 draws.
       */
      Tensor<1, dim>
      translation(const std::vector<Point<dim>>       &x,
                  const std::vector<BoundingBox<dim>> &others);

      /** How many times the solid re-entered. */
      unsigned int
      n_re_entries() const
      {
        return count;
      }

      /** The random state and the count, as text. */
      void
      save(std::ostream &out) const;

      void
      load(std::istream &in);

    private:
      /** Whether @p b, grown by the clearance, meets one of @p others. */
      bool
      overlaps(const BoundingBox<dim>              &b,
               const std::vector<BoundingBox<dim>> &others) const;

      ReEntryParameters parameters;
      std::string       solid;
      PeriodicBox<dim>  box;
      unsigned int      direction = 0;
      /** The boundary is the box's upper face in `direction`. */
      bool            upper = true;
      std::mt19937_64 rng;
      unsigned int    count = 0;
    };
  } // namespace fsi
} // namespace ifem

#endif
