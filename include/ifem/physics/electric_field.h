/**
 * @file
 * The quasi-static electric potential on the fluid mesh (DC or AC), its
 * field E = -grad phi and the energy density |E_rms|^2 with its gradient, for
 * the electrokinetic force terms and the output (doc/electrokinetics.md).
 */
#ifndef ifem_physics_electric_field_h
#define ifem_physics_electric_field_h

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <boost/signals2/connection.hpp>

namespace dealii
{
  template <int dim, int spacedim>
  class DataOut;
  template <int dim>
  class DataPostprocessor;
} // namespace dealii

namespace ifem
{
  class FieldSeries;

  namespace physics
  {
    using namespace dealii;

    /**
     * The entries of the subsection `Electric field`:
     * - `Mode`: `dc` solves div(sigma grad phi) = 0; `ac` solves the phasor
     *   equation div(eps* grad phi) = 0, eps* = eps - j sigma / omega.
     * - `Frequency` f in Hz (AC only; omega = 2 pi f; must be positive).
     * - `Conductivity` sigma and `Permittivity` eps of the medium (>= 0).
     * - `Electrodes`: `id : potential` items, comma-separated; in AC the
     *   potential is the phasor's amplitude (peak value), optionally
     *   followed by `: phase` in degrees. Every other boundary is
     *   insulating (zero normal current).
     * - `Re-solve interval`: the field is solved at step 0 and then every
     *   this many steps (0: once).
     * - `Polynomial degree` of the potential's FE_Q.
     * - `Linear solver`: `iterative` (CG for DC, GMRES for AC, with AMG) or
     *   `direct`; `Tolerance`: the iterative solver's relative residual.
     */
    struct ElectricFieldParameters
    {
      enum class Mode
      {
        dc,
        ac
      };

      /** One Dirichlet boundary: phi = amplitude e^{j phase}. */
      struct Electrode
      {
        types::boundary_id boundary_id;
        double             amplitude;
        double             phase_degrees;
      };

      /**
       * The material of the solids @p solids (a name of FSI/Solids, which
       * for a solid with copies stands for all of them), carried onto the
       * fluid mesh by their volume fraction (doc/electrokinetics.md).
       */
      struct SolidMedium
      {
        std::string solids;
        double      conductivity;
        double      permittivity;
      };

      Mode                     mode = Mode::dc;
      std::vector<SolidMedium> solid_media;
      double                   frequency    = 0.;
      double                   conductivity = 1.;
      double                   permittivity = 0.;
      std::vector<Electrode>   electrodes;
      unsigned int             resolve_interval = 0;
      unsigned int             degree           = 1;
      bool                     direct_solver    = false;
      double                   tolerance        = 1e-10;

      /** omega = 2 pi f (0 in DC). */
      double
      angular_frequency() const;

      /**
       * Whether the field is to be solved at time step @p step (step 0 is
       * the first).
       */
      bool
      resolve_due(const unsigned int step) const;

      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads the entries; throws InputError naming `Electric field/entry`
       * for a negative conductivity, permittivity or frequency, an AC
       * frequency of 0, a zero conductivity in DC, a malformed or repeated
       * electrode, a phase in DC, or a malformed or negative solid
       * medium.
       */
      void
      parse_parameters(ParameterHandler &prm);
    };

    /** The electric properties of the material in one cell. */
    struct Medium
    {
      double conductivity;
      double permittivity;
    };

    /**
     * The electric field at one point. The phasor convention is
     * phi(x, t) = Re{(phi_re + j phi_im)(x) e^{j omega t}} with amplitude
     * (peak) phasors, so |E_rms|^2 = (|E*_re|^2 + |E*_im|^2) / 2 (the time
     * average of |E*(t)|^2) in AC and |E*|^2 in DC. In DC the imaginary
     * parts are zero.
     */
    template <int dim>
    struct FieldValue
    {
      double phi_re = 0., phi_im = 0.;
      /** -grad phi of the discrete potential (discontinuous across cells,
          first order at a point). */
      Tensor<1, dim> E_re, E_im;
      /** The recovered field E* (continuous, second order on smooth
          meshes): the one for force terms. */
      Tensor<1, dim> E_star_re, E_star_im;
      /** |E_rms|^2 of E* and its gradient. */
      double         E2_rms = 0.;
      Tensor<1, dim> grad_E2_rms;
    };

    /**
     * The potential on a mesh given by its owner (the fluid's, in the same
     * parallel layout), with its own DoFHandler: FE_Q(p) for DC, a
     * two-component FESystem (Re phi, Im phi) for AC. The AC equation is
     * assembled as div((sigma + j omega eps) grad phi) = 0, which is
     * j omega times the eps* form and well scaled as omega -> 0.
     *
     * E = -grad phi is the gradient of the discrete potential, discontinuous
     * across cells. The recovered field E* is its L2 projection onto the
     * continuous FE_Q(p)^dim (per part), |E_rms|^2 is taken of E*, and its
     * gradient is the L2 projection G* of the cell-wise grad |E*|^2 =
     * 2 (grad E*)^T E*: one projection per derivative keeps each of them
     * close to second order on smooth meshes, where the cell-wise
     * derivatives of a Q1 field are first order at a point.
     *
     * The mesh is watched: after refinement or repartitioning the next
     * solve() sets the system up again.
     */
    template <int dim>
    class ElectricField
    {
    public:
      /** The cell's material, for the medium and later the solids. */
      using MediumFunction = std::function<Medium(
        const typename Triangulation<dim>::active_cell_iterator &)>;

      /**
       * Keeps references to @p triangulation and @p mapping, which must
       * outlive this object. Nothing is solved yet. Collective: throws
       * InputError naming `Electric field/Electrodes` if an electrode's
       * boundary id is not on the mesh.
       */
      ElectricField(const Triangulation<dim>      &triangulation,
                    const Mapping<dim>            &mapping,
                    const ElectricFieldParameters &parameters);

      ~ElectricField();

      /**
       * The material per locally owned cell; the default is the
       * parameters' medium everywhere.
       */
      void
      set_medium(const MediumFunction &medium);

      /**
       * Dirichlet data on @p boundary_id given by a function (1 component
       * in DC, 2 in AC: Re, Im), in place of (or in addition to) the
       * constant electrode potentials.
       */
      void
      set_boundary_potential(const types::boundary_id boundary_id,
                             const std::shared_ptr<const Function<dim>> &f);

      /**
       * A volume current source f in -div(sigma* grad phi) = f (1
       * component in DC, 2 in AC); none by default.
       */
      void
      set_source(const std::shared_ptr<const Function<dim>> &f);

      /**
       * Sets up (if the mesh changed), assembles and solves the potential
       * and recovers E*. Collective. Throws InputError naming
       * `Electric field/Electrodes` if an electrode's boundary id is not on
       * the mesh or there is no Dirichlet boundary, SolverFailure if the
       * linear solver does not converge.
       */
      void
      solve();

      /** Whether solve() has run on the current mesh. */
      bool
      is_solved() const;

      /**
       * The field at arbitrary points (any rank may ask for any points;
       * collective). Values at a point shared by several cells are their
       * average. Throws InputError if a point is outside the mesh.
       */
      std::vector<FieldValue<dim>>
      evaluate(const std::vector<Point<dim>> &points) const;

      /**
       * The field at the points of @p quadrature in a locally owned or
       * ghost @p cell of the triangulation (not collective).
       */
      std::vector<FieldValue<dim>>
      evaluate(const typename Triangulation<dim>::active_cell_iterator &cell,
               const Quadrature<dim> &quadrature) const;

      /**
       * Adds phi, E and |E_rms|^2 (named `phi`, `E`, `E2_rms`; `_re`,
       * `_im` parts in AC) to @p data_out, which must be attached to the
       * same triangulation and outlive the call of build_patches().
       */
      void
      add_data_vectors(DataOut<dim, dim> &data_out) const;

      /**
       * Writes phi, E and |E_rms|^2 to @p directory as
       * @p basename_NNNN.pvtu (NNNN = @p counter) with its .vtu pieces.
       * Collective. Returns the .pvtu's name (without the directory).
       */
      std::string
      write_output(const std::string &directory,
                   const std::string &basename,
                   const unsigned int counter = 0) const;

      /**
       * The same fields at @p time in the format of @p series (vtu: as
       * above, in @p directory; hdf5: @p basename_NNNN.h5), added to it.
       */
      void
      write_output(FieldSeries       &series,
                   const std::string &directory,
                   const std::string &basename,
                   const unsigned int counter,
                   const double       time) const;

      const ElectricFieldParameters &
      get_parameters() const;

      const DoFHandler<dim> &
      get_dof_handler() const;

      /** The potential, with ghost values. */
      const TrilinosWrappers::MPI::Vector &
      get_potential() const;

      /** The linear solver's iterations of the last solve (0: direct). */
      unsigned int
      last_iterations() const;

      /** The total number of potential DoFs. */
      types::global_dof_index
      n_dofs() const;

    private:
      void
      setup();

      void
      check_boundary_ids() const;

      void
      assemble();

      void
      solve_linear_system();

      void
      recover_field();

      /** The cell of this object's DoFHandler on @p cell. */
      typename DoFHandler<dim>::active_cell_iterator
      dof_cell(const typename Triangulation<dim>::active_cell_iterator &cell,
               const DoFHandler<dim> &dof_handler) const;

      const Triangulation<dim>     &triangulation;
      const Mapping<dim>           &mapping;
      const ElectricFieldParameters parameters;
      const unsigned int            n_parts;

      MediumFunction medium;
      std::map<types::boundary_id, std::shared_ptr<const Function<dim>>>
                                           boundary_functions;
      std::shared_ptr<const Function<dim>> source;

      FESystem<dim>             fe;
      DoFHandler<dim>           dof_handler;
      AffineConstraints<double> constraints;
      IndexSet                  locally_owned_dofs, locally_relevant_dofs;

      TrilinosWrappers::SparseMatrix system_matrix;
      /** AC: the block-diagonal |sigma*| stiffness the AMG is built on. */
      TrilinosWrappers::SparseMatrix preconditioner_matrix;
      TrilinosWrappers::MPI::Vector  system_rhs, solution;

      FESystem<dim>                  fe_field;
      DoFHandler<dim>                field_dof_handler;
      AffineConstraints<double>      field_constraints;
      TrilinosWrappers::SparseMatrix field_mass_matrix;
      /** E*, component p * dim + d for part p (Re, Im). */
      TrilinosWrappers::MPI::Vector field;
      /** G*_p, the projection of grad |E*_p|^2, in the same layout. */
      TrilinosWrappers::MPI::Vector field_energy_gradient;

      std::unique_ptr<DataPostprocessor<dim>> postprocessor;

      bool                                            mesh_changed = true;
      bool                                            solved       = false;
      unsigned int                                    iterations   = 0;
      std::vector<boost::signals2::scoped_connection> connections;
    };
  } // namespace physics
} // namespace ifem

#endif
