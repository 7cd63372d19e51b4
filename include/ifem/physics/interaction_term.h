/**
 * @file
 * Force terms that see every solid at once (pair potentials between
 * surfaces, bonds, walls), selected by name in `Interactions/Terms`
 * (doc/physics.md), and their registry.
 */
#ifndef ifem_physics_interaction_term_h
#define ifem_physics_interaction_term_h

#include <ifem/base/periodic_box.h>
#include <ifem/solid/surface_quadrature.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  namespace solid
  {
    template <int dim>
    class Solid;
  }

  namespace physics
  {
    using namespace dealii;

    template <int dim>
    class ElectricField;

    /**
     * A read-only view of one solid at the time the forces are evaluated:
     * its current node positions and velocities (node order of
     * solid::Solid::reference_positions()) and its surface quadrature
     * (solid::Solid::surface_quadrature()).
     */
    template <int dim>
    struct SolidView
    {
      const std::string                   &name;
      const std::vector<Point<dim>>       &positions;
      const std::vector<Tensor<1, dim>>   &velocities;
      const solid::SurfaceQuadrature<dim> &surface;
      /**
       * The solid itself, for terms that integrate over its volume
       * (solid::Solid::quadrature_positions(), body_force_nodal_forces()).
       */
      const solid::Solid<dim> *solid = nullptr;
    };

    /**
     * A force term on all solids. The FSI driver calls
     * add_nodal_forces() once per force evaluation (at the current
     * iterate of a sub-iterated step) and adds the forces to f_ext of
     * Eq. 13a in every coupling scheme; end_time_step() once per accepted
     * time step; save() and load() with its checkpoint. Implementations
     * must give the same result on every rank (the views are identical on
     * all ranks).
     */
    template <int dim>
    class InteractionTerm
    {
    public:
      virtual ~InteractionTerm() = default;

      /** The name it is registered under. */
      virtual std::string
      name() const = 0;

      /**
       * Adds the nodal forces on every solid into @p forces (forces[s][a]
       * for node a of solid s, sized by the caller, zero or holding other
       * terms' forces) and returns the term's energy Phi_h at this
       * configuration (0 if has_energy() is false). Where there is an
       * energy, the forces are exactly -dPhi_h/dx_a.
       */
      virtual double
      add_nodal_forces(
        const std::vector<SolidView<dim>>        &solids,
        const double                              time,
        std::vector<std::vector<Tensor<1, dim>>> &forces) const = 0;

      /**
       * Gives the term the fluid mesh and its mapping. The FSI driver calls
       * it once the fluid mesh is final at the set-up (after the refinement
       * near the solids, or the mesh of a restart) and again after every
       * refinement during the run, before the next add_nodal_forces(). The
       * triangulation may be distributed: a term that needs the fluid's
       * geometry gathers it from all ranks, so that it sees the same on
       * every rank. The default ignores the mesh.
       */
      virtual void
      set_fluid_mesh(const Triangulation<dim> &triangulation,
                     const Mapping<dim>       &mapping)
      {
        (void)triangulation;
        (void)mapping;
      }

      /**
       * Whether the term puts forces between the solids @p a and @p b
       * (indices into the views; a == b: self-contact). The driver warns
       * of solids that come into contact without such a term.
       */
      virtual bool
      acts_between(const unsigned int a, const unsigned int b) const
      {
        (void)a;
        (void)b;
        return false;
      }

      /**
       * The k of a penalty k (V - V_0)^2 / (2 V_0) on the volume that
       * solid @p s encloses (solid::Solid::enclosed_volume()), if this
       * term's force on it is that penalty's; 0 otherwise. With `FSI/
       * Coupling scheme = implicit` the driver takes that force at the
       * end of the step, inside the fluid's Newton solve
       * (fsi::ImplicitElasticity), and sets set_volume_force_implicit():
       * add_nodal_forces() then returns the energy and adds no force.
       */
      virtual double
      enclosed_volume_stiffness(const unsigned int s) const
      {
        (void)s;
        return 0.;
      }

      /** See enclosed_volume_stiffness(). */
      void
      set_volume_force_implicit(const bool implicit)
      {
        volume_force_implicit = implicit;
      }

      /** Whether add_nodal_forces() returns an energy. */
      virtual bool
      has_energy() const
      {
        return false;
      }

      /**
       * Advances the term's state (bonds, activation, random numbers) at
       * the end of an accepted time step with the solids at t^{n+1}; never
       * inside sub-iterations or Newton iterations.
       */
      virtual void
      end_time_step(const std::vector<SolidView<dim>> &solids,
                    const double                       time)
      {
        (void)solids;
        (void)time;
      }

      /**
       * Whether the term needs the electric field (`subsection Electric
       * field` of the scene); the driver refuses such a term without one.
       */
      virtual bool
      uses_electric_field() const
      {
        return false;
      }

      /**
       * Gives the term the driver's electric field, before the first force
       * evaluation. The field is solved (and re-solved as `Electric
       * field/Re-solve interval` says) before the terms are evaluated;
       * ElectricField::evaluate() is collective, and every rank evaluates
       * the terms with the same views.
       */
      virtual void
      set_electric_field(const ElectricField<dim> &field)
      {
        (void)field;
      }

      /** Writes the term's state as whitespace-separated text. */
      virtual void
      save(std::ostream &out) const
      {
        (void)out;
      }

      /** Reads what save() wrote; throws InputError if it does not fit. */
      virtual void
      load(std::istream &in)
      {
        (void)in;
      }

      /**
       * The periodic directions of the fluid domain (the FSI driver sets
       * them before the first evaluation): a term that sees them lets the
       * solids interact with each other's periodic images.
       */
      void
      set_periodic_box(const PeriodicBox<dim> &box)
      {
        periodic_box = box;
      }

    protected:
      PeriodicBox<dim> periodic_box;
      /** Set by set_volume_force_implicit(). */
      bool volume_force_implicit = false;
    };

    /**
     * The solids @p name stands for in a term's entries: the solid of that
     * name, or, if there is none, the copies `name_1`, `name_2`, ... of a
     * solid whose subsection places copies (doc/fsi.md); empty if neither.
     */
    std::vector<unsigned int>
    solids_named(const std::string              &name,
                 const std::vector<std::string> &solid_names);

    /**
     * `Solids` of a term: a comma-separated list of names of
     * `FSI/Solids` (a solid with copies stands for all of them), or
     * `all`. Returns their indices; InputError naming
     * @p entry for an unknown or repeated name or an empty list.
     */
    std::vector<unsigned int>
    parse_solid_list(const std::string              &list,
                     const std::vector<std::string> &solid_names,
                     const std::string              &entry);

    /**
     * The force terms `Interactions/Terms` can name. A term registers
     * itself with IFEM_REGISTER_FORCE_TERM in its .cc file.
     */
    struct ForceTermRegistry
    {
      struct Entry
      {
        std::string name;
        std::string description;
        /** Declares the term's entries in its subsection (entered). */
        std::function<void(ParameterHandler &)> declare_parameters;
        /**
         * Creates the term from its subsection (entered) and the names of
         * the solids (`FSI/Solids`).
         */
        std::function<
          std::unique_ptr<InteractionTerm<2>>(ParameterHandler &,
                                              const std::vector<std::string> &)>
          create_2d;
        std::function<
          std::unique_ptr<InteractionTerm<3>>(ParameterHandler &,
                                              const std::vector<std::string> &)>
          create_3d;
      };

      static std::vector<Entry> &
      entries();

      /** The entry called @p name, or null. */
      static const Entry *
      find(const std::string &name);

      /** "lennard-jones, morse, ...": the names, for messages. */
      static std::string
      names();

      static bool
      add(Entry entry);
    };

    /**
     * `subsection Interactions`: `Terms` (a comma-separated list of
     * registered names, each optionally with a label, `LABEL:NAME`) and
     * one subsection per listed term, named by its label (the name where
     * there is none) with its entries. Only the listed terms' subsections
     * are declared, so an entry of a term that is not listed is refused.
     * Labels let a scene have two terms of one type (`rbc:morse,
     * wall:morse`).
     */
    struct InteractionParameters
    {
      /** The registered names of the terms in `Interactions/Terms`. */
      std::vector<std::string> terms;
      /** Their labels (subsections, statistics columns), in order. */
      std::vector<std::string> labels;

      /**
       * Declares `Interactions/Terms` and the subsections of the terms it
       * lists in @p prm_text (the parameter file); InputError naming
       * `Interactions/Terms` for a name that is not registered.
       */
      static void
      declare_parameters(ParameterHandler &prm, const std::string &prm_text);

      /** Reads `Terms`; InputError for an unknown or repeated name. */
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * Creates the listed terms from their subsections, for the solids
       * @p solid_names; InputError naming the entry at fault.
       */
      template <int dim>
      std::vector<std::unique_ptr<InteractionTerm<dim>>>
      create_terms(ParameterHandler               &prm,
                   const std::vector<std::string> &solid_names) const;
    };
  } // namespace physics
} // namespace ifem

/**
 * Registers the class template CLASS<dim> as the force term NAME. CLASS
 * has a static declare_parameters(ParameterHandler &) and a constructor
 * CLASS(ParameterHandler &, const std::vector<std::string> &solid_names)
 * that reads its subsection (entered by the caller).
 */
#define IFEM_REGISTER_FORCE_TERM(NAME, DESCRIPTION, CLASS)           \
  namespace                                                          \
  {                                                                  \
    const bool ifem_registered_force_term_##CLASS                    \
      = ::ifem::physics::ForceTermRegistry::add(                     \
        {NAME,                                                       \
         DESCRIPTION,                                                \
         [](::dealii::ParameterHandler &prm) {                       \
           CLASS<2>::declare_parameters(prm);                        \
         },                                                          \
         [](::dealii::ParameterHandler     &prm,                     \
            const std::vector<std::string> &names)                   \
           -> std::unique_ptr<::ifem::physics::InteractionTerm<2>> { \
           return std::make_unique<CLASS<2>>(prm, names);            \
         },                                                          \
         [](::dealii::ParameterHandler     &prm,                     \
            const std::vector<std::string> &names)                   \
           -> std::unique_ptr<::ifem::physics::InteractionTerm<3>> { \
           return std::make_unique<CLASS<3>>(prm, names);            \
         }});                                                        \
  }

#endif
