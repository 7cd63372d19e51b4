/**
 * @file
 * The periodic directions of a box-shaped fluid domain: wrapping a point
 * into the box, and the translations to the periodic images. Shared by the
 * coupling (kernel supports across a periodic pair of boundaries), the
 * interaction terms (pair potentials through it) and the FSI driver.
 */
#ifndef ifem_base_periodic_box_h
#define ifem_base_periodic_box_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <deal.II/grid/tria.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * The box [lower, upper] of a fluid domain and which of its directions
   * are periodic: direction d is periodic with period L_d = upper_d -
   * lower_d when the faces x_d = lower_d and x_d = upper_d are identified.
   * Without a periodic direction the box does nothing (wrap() is the
   * identity, image_shifts() is empty).
   */
  template <int dim>
  struct PeriodicBox
  {
    Point<dim>            lower, upper;
    std::array<bool, dim> periodic{};

    /** Whether some direction is periodic. */
    bool
    any() const
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic[d])
          return true;
      return false;
    }

    double
    period(const unsigned int d) const
    {
      return upper[d] - lower[d];
    }

    /**
     * The translation by whole periods that brings @p x into [lower,
     * upper) in every periodic direction (zero in the others).
     */
    Tensor<1, dim>
    wrap_shift(const Point<dim> &x) const
    {
      Tensor<1, dim> shift;
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic[d])
          {
            const double L = period(d);
            shift[d]       = -L * std::floor((x[d] - lower[d]) / L);
          }
      return shift;
    }

    /** @p x translated into the box by whole periods. */
    Point<dim>
    wrap(const Point<dim> &x) const
    {
      return x + wrap_shift(x);
    }

    /**
     * The 3^k - 1 translations sum_d n_d L_d e_d, n_d in {-1, 0, 1} over
     * the k periodic directions, but for zero: the neighbouring images.
     */
    std::vector<Tensor<1, dim>>
    image_shifts() const
    {
      std::vector<Tensor<1, dim>> shifts(1);
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic[d])
          {
            std::vector<Tensor<1, dim>> next;
            for (const auto &s : shifts)
              for (const int n : {-1, 0, 1})
                {
                  Tensor<1, dim> t = s;
                  t[d] += n * period(d);
                  next.push_back(t);
                }
            shifts = std::move(next);
          }
      std::vector<Tensor<1, dim>> result;
      for (const auto &s : shifts)
        if (s.norm_square() > 0.)
          result.push_back(s);
      return result;
    }
  };

  /**
   * The periodic box of a fluid mesh: [lower, upper] its bounding box,
   * direction d periodic for each (a, b, d) of @p pairs (boundary ids a
   * and b identified by a translation along d, as in the fluid's
   * `Boundary conditions` of type periodic). The faces of a and b must be
   * the planes x_d = lower_d and x_d = upper_d: InputError naming
   * @p entry otherwise. Collective on the triangulation's communicator.
   */
  template <int dim>
  PeriodicBox<dim>
  make_periodic_box(const Triangulation<dim>                       &tria,
                    const std::vector<std::array<unsigned int, 3>> &pairs,
                    const std::string &entry = "Boundary conditions");
} // namespace ifem

#endif
