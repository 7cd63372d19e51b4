// The volume flux through a set of boundaries (`Monitors/Flux boundaries`,
// doc/monitors.md): the flow rate of a channel at its inlet or outlet.

#include <ifem/base/exceptions.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>

#include <algorithm>
#include <string>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    double
    Monitors<dim>::compute_flux(const Mapping<dim>    &mapping,
                                const DoFHandler<dim> &dof_handler,
                                const TrilinosWrappers::MPI::Vector   &solution,
                                const std::vector<types::boundary_id> &ids)
    {
      AssertThrow(dof_handler.get_fe().n_components() == dim + 1,
                  ExcMessage("The fluid monitors need a DoFHandler with "
                             "dim velocity components and one pressure "
                             "component."));
      const QGauss<dim - 1> quadrature(dof_handler.get_fe().degree + 1);
      FEFaceValues<dim>     fv(mapping,
                           dof_handler.get_fe(),
                           quadrature,
                           update_values | update_normal_vectors
                             | update_JxW_values);
      const FEValuesExtractors::Vector velocities(0);
      std::vector<Tensor<1, dim>>      u(quadrature.size());

      double       flux    = 0;
      unsigned int n_faces = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->at_boundary())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && std::find(ids.begin(),
                             ids.end(),
                             cell->face(f)->boundary_id())
                     != ids.end())
              {
                ++n_faces;
                fv.reinit(cell, f);
                fv[velocities].get_function_values(solution, u);
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  flux += u[q] * fv.normal_vector(q) * fv.JxW(q);
              }
      const MPI_Comm comm = dof_handler.get_communicator();
      if (Utilities::MPI::sum(n_faces, comm) == 0)
        {
          std::string list;
          for (const auto id : ids)
            list += (list.empty() ? "" : ", ") + std::to_string(id);
          throw InputError("Monitors/Flux boundaries: the mesh has no "
                           "boundary face with id "
                           + list);
        }
      return Utilities::MPI::sum(flux, comm);
    }

    template double
    Monitors<2>::compute_flux(const Mapping<2> &,
                              const DoFHandler<2> &,
                              const TrilinosWrappers::MPI::Vector &,
                              const std::vector<types::boundary_id> &);
    template double
    Monitors<3>::compute_flux(const Mapping<3> &,
                              const DoFHandler<3> &,
                              const TrilinosWrappers::MPI::Vector &,
                              const std::vector<types::boundary_id> &);
  } // namespace fluid
} // namespace ifem
