/**
 * @file
 * Pair potentials between the surfaces of solids (doc/physics.md): Morse
 * (Eq. 20-21 of the paper), Lennard-Jones and a linear spring, each with a
 * cut-off radius, integrated over the surface quadrature of both solids.
 */
#ifndef ifem_physics_surface_potentials_h
#define ifem_physics_surface_potentials_h

#include <ifem/physics/interaction_term.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  namespace physics
  {
    /**
     * Phi_h = sum over pairs of surface quadrature points (p on solid A, q
     * on solid B, |x_p - x_q| < r_c) of (phi(r) - phi(r_c)) w_p w_q, with
     * the reference area weights w; the shift by phi(r_c) keeps Phi_h
     * continuous when a pair crosses the cut-off and does not change the
     * force. The nodal force is f_a = -dPhi_h/dx_a = -sum_p N_a(xi_p)
     * dPhi_h/dx_p exactly. For a self pair A:A each unordered pair of
     * points counts once, and points on the same boundary face or on two
     * faces that share a node are left out (they are neighbours along the
     * surface, not across a gap). The points within r_c are found with one
     * rtree over the surface points of all solids of the pairs (built once
     * per evaluation), so the cost is N log N in the number of points.
     *
     * Entries (in the term's subsection): `Pairs` (`A:B, A:A` or `all`,
     * every pair of two different solids; a name G that is the name of a
     * solid's copies stands for every copy G_k: `G:G` every pair of two
     * copies, `G:B` every copy with B) and `Cut-off radius`; the derived
     * class adds its potential's.
     */
    template <int dim>
    class SurfacePairPotential : public InteractionTerm<dim>
    {
    public:
      /** The pairs of solids (indices into FSI/Solids). */
      const std::vector<std::pair<unsigned int, unsigned int>> &
      pairs() const;

      /** r_c. */
      double
      cutoff_radius() const;

      /** The potential phi(r). */
      virtual double
      phi(const double r) const = 0;

      /** phi'(r). */
      virtual double
      dphi(const double r) const = 0;

      double
      add_nodal_forces(
        const std::vector<SolidView<dim>>        &solids,
        const double                              time,
        std::vector<std::vector<Tensor<1, dim>>> &forces) const override;

      /**
       * The same forces and energy as add_nodal_forces(), pair by pair with
       * a tree per solid (each point of A queries B's tree): the reference
       * the one-tree search is tested against.
       */
      double
      add_nodal_forces_per_pair(
        const std::vector<SolidView<dim>>        &solids,
        std::vector<std::vector<Tensor<1, dim>>> &forces) const;

      bool
      has_energy() const override
      {
        return true;
      }

      bool
      acts_between(const unsigned int a, const unsigned int b) const override;

    protected:
      /** Declares `Pairs` and `Cut-off radius`. */
      static void
      declare_common_parameters(ParameterHandler &prm);

      /**
       * Reads `Pairs` and `Cut-off radius` of the subsection
       * `Interactions/@p term` (entered); InputError naming the entry.
       */
      void
      parse_common_parameters(ParameterHandler               &prm,
                              const std::string              &term,
                              const std::vector<std::string> &solid_names);

      /** InputError naming `Interactions/@p term/@p entry` if x < 0. */
      static void
      check_non_negative(const double       x,
                         const std::string &term,
                         const std::string &entry);

      /**
       * InputError naming `Interactions/@p term/Cut-off radius` if r_c is
       * not above @p length (r0, sigma, lambda: named by @p entry).
       */
      void
      check_cutoff_above(const double       length,
                         const std::string &term,
                         const std::string &entry) const;

    private:
      /** The pairs, a <= b, sorted. */
      std::vector<std::pair<unsigned int, unsigned int>> solid_pairs;
      double                                             cutoff = 0;
    };

    /**
     * `morse`: phi(r) = D_e [e^{2 beta (r0 - r)} - 2 e^{beta (r0 - r)}]
     * (Eq. 20; the force of Eq. 21).
     */
    template <int dim>
    class MorsePotential : public SurfacePairPotential<dim>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm);
      MorsePotential(ParameterHandler               &prm,
                     const std::vector<std::string> &solid_names);
      std::string
      name() const override
      {
        return "morse";
      }
      double
      phi(const double r) const override;
      double
      dphi(const double r) const override;

    private:
      double D_e = 0, beta = 0, r0 = 0;
    };

    /** `lennard-jones`: phi(r) = 4 eps [(sigma/r)^12 - (sigma/r)^6]. */
    template <int dim>
    class LennardJonesPotential : public SurfacePairPotential<dim>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm);
      LennardJonesPotential(ParameterHandler               &prm,
                            const std::vector<std::string> &solid_names);
      std::string
      name() const override
      {
        return "lennard-jones";
      }
      double
      phi(const double r) const override;
      double
      dphi(const double r) const override;

    private:
      double epsilon = 0, sigma = 0;
    };

    /** `spring`: phi(r) = k (r - lambda)^2 / 2. */
    template <int dim>
    class SpringPotential : public SurfacePairPotential<dim>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm);
      SpringPotential(ParameterHandler               &prm,
                      const std::vector<std::string> &solid_names);
      std::string
      name() const override
      {
        return "spring";
      }
      double
      phi(const double r) const override;
      double
      dphi(const double r) const override;

    private:
      double stiffness = 0, rest_length = 0;
    };
  } // namespace physics
} // namespace ifem

#endif
