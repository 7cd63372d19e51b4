// The FSI driver's state per solid, shared by the driver's source files
// (not installed).
#ifndef ifem_source_fsi_solid_data_h
#define ifem_source_fsi_solid_data_h

#include <ifem/coupling/transfer.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/re_entry.h>
#include <ifem/physics/force_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  namespace fsi
  {
    /** Everything the driver keeps per solid. */
    template <int dim>
    struct FSIProblem<dim>::SolidData
    {
      std::string name;
      /** The CopyGroup the solid is a copy in, or -1. */
      int                                group = -1;
      std::unique_ptr<solid::Solid<dim>> solid;
      /** The nodes on the solid's boundary (for the contact searches). */
      std::vector<unsigned int> surface_nodes;
      /** The smallest cell diameter of the reference mesh. */
      double                                   element_size = 0;
      std::unique_ptr<coupling::Transfer<dim>> nodes, qpoints;
      /** The components the solid's Dirichlet boundaries hold, per node. */
      const std::vector<std::array<bool, dim>> &
      fixed() const
      {
        return solid->clamped_components();
      }
      /** The DoFs of each node (node order of the solid). */
      const std::vector<std::array<types::global_dof_index, dim>> &
      node_dofs() const
      {
        return solid->node_dof_indices();
      }
      /** v_s^n and v_s^{n-1}. */
      std::vector<Tensor<1, dim>> v, v_old;
      /** d^n at the start of the step (restored after a failure). */
      Vector<double> u_start;
      /** The last FSI force (Eq. 13a) and its spread image. */
      std::vector<Tensor<1, dim>>                           force;
      TrilinosWrappers::MPI::Vector                         spread;
      std::vector<std::unique_ptr<physics::ForceTerm<dim>>> terms;
      /** The interaction terms' nodal forces of the last evaluation. */
      std::vector<Tensor<1, dim>> interaction_force;
      double                      volume_0 = 0;
      /**
       * The FSI force on the held components of the last force evaluation:
       * the reaction of the support. It is not spread: the support (e.g.
       * the cylinder a flag is clamped to) takes it, not the fluid.
       */
      Tensor<1, dim> support_force;
      /** int v_s dOmega_0 at the last statistics row (for d/dt of it). */
      Tensor<1, dim> velocity_integral;
      /**
       * semi-implicit and implicit: the lumped excess mass (rho_s - rho_f)
       * int N_a dOmega_0 per node (zero on nodes held in every component),
       * its spread image, and the inertia force -sum_J m_J (du/dt)_J it put
       * on the fluid in the last step.
       */
      std::vector<double>           lumped_mass;
      TrilinosWrappers::MPI::Vector spread_mass;
      Tensor<1, dim>                implicit_inertia;
      /** d^{n-1} (the implicit scheme's BDF2 position rule). */
      Vector<double> u_old;
      /** implicit: the elastic force f_int(P_s) at d^n, per node. */
      std::vector<Tensor<1, dim>> elastic_force_n;
      /** `<name>/Re-entry` and its rule (null without a boundary). */
      ReEntryParameters             re_entry_parameters;
      std::unique_ptr<ReEntry<dim>> re_entry;
      /**
       * `FSI/Rigid solids`: whether the solid is rigid, its nodal masses
       * w_a = int N_a dOmega_0 (the projection's weights), and the
       * W-norm of the non-rigid part of the last interpolated velocity
       * over that of the velocity.
       */
      bool                rigid = false;
      std::vector<double> rigid_weights;
      double              rigid_deviation = 0;
      /** Power of the last step: sum f.v_s and F.v. */
      double power_solid = 0, power_fluid = 0;
    };
  } // namespace fsi
} // namespace ifem

#endif
