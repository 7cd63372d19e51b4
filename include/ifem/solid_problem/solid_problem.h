/**
 * @file
 * The driver of `Problem type = solid`: one solid (the top-level `Mesh`,
 * `Solid` and `Output` subsections) or several named solids (`Solid
 * problem/Solids`), with the force terms of `subsection Interactions`
 * between and on them (doc/solid.md).
 */
#ifndef ifem_solid_problem_solid_problem_h
#define ifem_solid_problem_solid_problem_h

#include <ifem/base/parameters.h>
#include <ifem/base/time_stepping.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  class Statistics;

  namespace physics
  {
    template <int dim>
    class InteractionTerm;
  }

  namespace solid
  {
    using namespace dealii;

    template <int dim>
    class Solid;

    /**
     * The solid-only driver. Without interaction terms and without
     * `Solid problem/Solids` it is the one solid's own run (Solid::run():
     * statics or dynamics). With `Interactions/Terms` or named solids it
     * integrates all solids
     * together with the Newmark rule (`Solid/Time integration/Scheme =
     * newmark`, the same time step in every solid): in each time step the
     * terms' nodal forces f(x^{n+1}) enter every solid's residual at the
     * new configuration,
     *   M a^{n+1} + f_int(u^{n+1}) = f_ext + f_terms(x^{n+1}),
     * so that with Beta = 1/4, Gamma = 1/2 the discrete energy
     * 1/2 v.M v + W_h + sum of the terms' Phi_h changes only by the
     * trapezoidal rule's error of the nonlinear forces (second order in
     * dt). The Newton iteration runs over all solids at once; its Jacobian
     * is each solid's own tangent without the terms' derivative, so in
     * the terms it is a fixed-point iteration: every iteration evaluates
     * the terms at the current iterate, and the step has converged when
     * every solid's full residual meets that solid's `Solid/Solver`
     * tolerances.
     */
    template <int dim>
    class SolidProblem : public Problem
    {
    public:
      /**
       * Declares `Solid problem/Solids`, `Interactions` and, for the
       * solid names in @p prm_text, one subsection per name with the
       * solid's entries and the driver's `Output`; without names, the
       * top-level `Mesh`, `Solid` and `Output` of the one solid.
       */
      static void
      declare_parameters(ParameterHandler &prm, const std::string &prm_text);

      /**
       * Reads and checks every entry and builds the solids and the terms.
       * InputError naming the entry at fault: a reserved or repeated
       * solid name, a set `NAME/Output` entry (the driver's `Output`
       * decides), time integration entries that differ between solids,
       * a scheme other than newmark with terms or named solids.
       */
      explicit SolidProblem(ParameterHandler &prm);

      ~SolidProblem() override;

      /** Runs the scene (see the class description). */
      void
      run() override;

      /** The number of solids. */
      unsigned int
      n_solids() const;

      /** Solid @p i (in the order of `Solid problem/Solids`). */
      Solid<dim> &
      get_solid(const unsigned int i);

      /** The name of solid @p i (`solid` for the one-solid form). */
      const std::string &
      solid_name(const unsigned int i) const;

      /**
       * The sum of the terms' Phi_h at their last evaluation (the accepted
       * state after a time step).
       */
      double
      potential_energy() const;

    private:
      /**
       * The terms' nodal forces on every solid at the current iterate
       * (forces[s][a], node order), and their energies into
       * #term_energies. Empty vectors if there are no terms.
       */
      std::vector<std::vector<Tensor<1, dim>>>
      evaluate_terms(const double time);

      /** The terms' end_time_step() with the solids at @p time. */
      void
      end_term_step(const double time);

      /** Sets the initial state of all solids (a0 with the terms' forces). */
      void
      initialize();

      /**
       * One Newmark step of size @p dt of all solids. Throws SolverFailure
       * (the solids back at t^n) if Newton does not converge.
       */
      void
      do_time_step(const double dt);

      /** The statistics row of the state at @p time. */
      void
      record_statistics(const unsigned int step, const double time);

      /** Writes every solid's fields. */
      void
      write_output(const unsigned int step, const double time);

      /** Runs the coupled dynamics (terms or named solids). */
      void
      run_dynamics();

      ParameterHandler  &prm;
      MPI_Comm           comm;
      ConditionalOStream pcout;

      OutputParameters                                            output;
      std::vector<std::string>                                    names;
      std::vector<std::unique_ptr<Solid<dim>>>                    solids;
      std::vector<std::unique_ptr<physics::InteractionTerm<dim>>> terms;
      std::vector<std::string>                                    term_names;
      std::vector<double>                                         term_energies;
      /** Terms or named solids: the solids step together (run_dynamics()). */
      bool coupled = false;
      /** The time step, end time and Newton limit all solids share. */
      double       time_step = 0, end_time = 0;
      unsigned int max_newton_iterations  = 0;
      unsigned int last_newton_iterations = 0, last_linear_iterations = 0;

      std::unique_ptr<Statistics> statistics;
      double                      wall_start = 0;
    };
  } // namespace solid
} // namespace ifem

#endif
