// The electric field at points: FieldValue from the potential and the
// recovered E* and grad |E_rms|^2, at arbitrary points on any rank
// (RemotePointEvaluation) and at a cell's quadrature points.
#include <ifem/base/exceptions.h>
#include <ifem/physics/electric_field.h>

#include <deal.II/base/mpi_remote_point_evaluation.h>

#include <deal.II/fe/fe_values.h>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      /** The field value from phi's values and gradients ([part]), E* and
          G* ([part * dim + d]). */
      template <int dim>
      FieldValue<dim>
      field_value(const unsigned int                 n_parts,
                  const std::vector<double>         &phi,
                  const std::vector<Tensor<1, dim>> &grad_phi,
                  const Vector<double>              &E_star,
                  const Vector<double>              &G_star)
      {
        FieldValue<dim> v;
        v.phi_re = phi[0];
        v.E_re   = -grad_phi[0];
        if (n_parts == 2)
          {
            v.phi_im = phi[1];
            v.E_im   = -grad_phi[1];
          }
        for (unsigned int d = 0; d < dim; ++d)
          {
            v.E_star_re[d] = E_star[d];
            if (n_parts == 2)
              v.E_star_im[d] = E_star[dim + d];
          }
        // |E_rms|^2 = f sum_p |E*_p|^2, f = 1/2 for amplitude phasors.
        const double factor = n_parts == 2 ? 0.5 : 1.;
        for (unsigned int p = 0; p < n_parts; ++p)
          for (unsigned int d = 0; d < dim; ++d)
            {
              v.E2_rms += factor * E_star[p * dim + d] * E_star[p * dim + d];
              v.grad_E2_rms[d] += factor * G_star[p * dim + d];
            }
        return v;
      }
    } // namespace



    namespace
    {
      /** A FieldValue as the flat tensor RemotePointEvaluation sends. */
      template <int dim>
      constexpr int packed_size = 3 + 5 * dim;

      template <int dim>
      Tensor<1, packed_size<dim>>
      pack(const FieldValue<dim> &v)
      {
        Tensor<1, packed_size<dim>> t;
        t[0] = v.phi_re;
        t[1] = v.phi_im;
        t[2] = v.E2_rms;
        for (unsigned int d = 0; d < dim; ++d)
          {
            t[3 + d]           = v.E_re[d];
            t[3 + dim + d]     = v.E_im[d];
            t[3 + 2 * dim + d] = v.grad_E2_rms[d];
            t[3 + 3 * dim + d] = v.E_star_re[d];
            t[3 + 4 * dim + d] = v.E_star_im[d];
          }
        return t;
      }

      template <int dim>
      FieldValue<dim>
      unpack(const Tensor<1, packed_size<dim>> &t)
      {
        FieldValue<dim> v;
        v.phi_re = t[0];
        v.phi_im = t[1];
        v.E2_rms = t[2];
        for (unsigned int d = 0; d < dim; ++d)
          {
            v.E_re[d]        = t[3 + d];
            v.E_im[d]        = t[3 + dim + d];
            v.grad_E2_rms[d] = t[3 + 2 * dim + d];
            v.E_star_re[d]   = t[3 + 3 * dim + d];
            v.E_star_im[d]   = t[3 + 4 * dim + d];
          }
        return v;
      }
    } // namespace



    template <int dim>
    std::vector<FieldValue<dim>>
    ElectricField<dim>::evaluate(const std::vector<Point<dim>> &points) const
    {
      AssertThrow(solved, ExcMessage("ElectricField::solve() has not run"));
      Utilities::MPI::RemotePointEvaluation<dim> evaluation;
      evaluation.reinit(points, triangulation, mapping);
      for (unsigned int i = 0; i < points.size(); ++i)
        if (!evaluation.point_found(i))
          throw InputError("Electric field: the point "
                           + point_string(points[i]) + " is outside the mesh");

      // Each rank evaluates the points in its cells, at their reference
      // coordinates, and sends the results to the rank that asked.
      using Packed = Tensor<1, packed_size<dim>>;
      const auto on_cells =
        [&](const ArrayView<Packed> &values,
            const typename Utilities::MPI::RemotePointEvaluation<dim>::CellData
              &cell_data) {
          for (unsigned int i = 0; i < cell_data.cells.size(); ++i)
            {
              const typename Triangulation<dim>::active_cell_iterator cell(
                &triangulation,
                cell_data.cells[i].first,
                cell_data.cells[i].second);
              const unsigned int begin = cell_data.reference_point_ptrs[i],
                                 end   = cell_data.reference_point_ptrs[i + 1];
              const std::vector<Point<dim>> unit_points(
                cell_data.reference_point_values.begin() + begin,
                cell_data.reference_point_values.begin() + end);
              const auto cell_values
                = evaluate(cell, Quadrature<dim>(unit_points));
              for (unsigned int q = 0; q < cell_values.size(); ++q)
                values[begin + q] = pack(cell_values[q]);
            }
        };
      std::vector<Packed> results, buffer;
      evaluation.template evaluate_and_process<Packed>(results,
                                                       buffer,
                                                       on_cells);

      // A point on a face or vertex gets the average of its cells.
      std::vector<FieldValue<dim>> values(points.size());
      if (evaluation.is_map_unique())
        for (unsigned int i = 0; i < points.size(); ++i)
          values[i] = unpack<dim>(results[i]);
      else
        {
          const auto &ptr = evaluation.get_point_ptrs();
          for (unsigned int i = 0; i < points.size(); ++i)
            {
              Packed sum;
              for (unsigned int k = ptr[i]; k < ptr[i + 1]; ++k)
                sum += results[k];
              values[i] = unpack<dim>(sum / double(ptr[i + 1] - ptr[i]));
            }
        }
      return values;
    }



    template <int dim>
    std::vector<FieldValue<dim>>
    ElectricField<dim>::evaluate(
      const typename Triangulation<dim>::active_cell_iterator &cell,
      const Quadrature<dim>                                   &quadrature) const
    {
      AssertThrow(solved, ExcMessage("ElectricField::solve() has not run"));
      Assert(cell->is_locally_owned() || cell->is_ghost(),
             ExcMessage("the cell must be locally owned or a ghost"));
      FEValues<dim> fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients);
      FEValues<dim> fe_values_field(mapping,
                                    fe_field,
                                    quadrature,
                                    update_values);
      fe_values.reinit(dof_cell(cell, dof_handler));
      fe_values_field.reinit(dof_cell(cell, field_dof_handler));

      const unsigned int                       nq = quadrature.size();
      std::vector<Vector<double>>              phi(nq, Vector<double>(n_parts));
      std::vector<std::vector<Tensor<1, dim>>> grad_phi(
        nq,
        std::vector<Tensor<1, dim>>(n_parts));
      std::vector<Vector<double>> E_star(nq, Vector<double>(n_parts * dim));
      std::vector<Vector<double>> G_star(nq, Vector<double>(n_parts * dim));
      fe_values.get_function_values(solution, phi);
      fe_values.get_function_gradients(solution, grad_phi);
      fe_values_field.get_function_values(field, E_star);
      fe_values_field.get_function_values(field_energy_gradient, G_star);

      std::vector<FieldValue<dim>> values(nq);
      for (unsigned int q = 0; q < nq; ++q)
        values[q]
          = field_value(n_parts,
                        std::vector<double>(phi[q].begin(), phi[q].end()),
                        grad_phi[q],
                        E_star[q],
                        G_star[q]);
      return values;
    }

#define IFEM_INSTANTIATE(dim)                                         \
  template std::vector<FieldValue<dim>> ElectricField<dim>::evaluate( \
    const std::vector<Point<dim>> &) const;                           \
  template std::vector<FieldValue<dim>> ElectricField<dim>::evaluate( \
    const typename Triangulation<dim>::active_cell_iterator &,        \
    const Quadrature<dim> &) const;

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace physics
} // namespace ifem
