#include <ifem/base/exceptions.h>
#include <ifem/coupling/kernels.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "describe_point.h"

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      // Solves M c = e_1 for the (dim+1)x(dim+1) symmetric moment matrix M.
      // M is scaled to a unit diagonal first: that is a change of the linear
      // basis p(y) -> D p(y), which leaves the shape functions unchanged but
      // makes the pivots comparable whatever the cell size. Returns false
      // if M is singular (a pivot below the tolerance).
      template <int n>
      bool
      solve_moment_system(const double *M_in, std::array<double, n> &c)
      {
        std::array<double, n> s;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double d = M_in[i * n + i];
            if (!(d > 0.) || !std::isfinite(d))
              return false;
            s[i] = 1. / std::sqrt(d);
          }
        double M[n][n], L[n][n];
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              M[i][j] = s[i] * M_in[i * n + j] * s[j];
              L[i][j] = 0.;
            }
        // Cholesky M = L L^T. The scaled M has ones on the diagonal, so a
        // pivot below 1e-10 means a condition number beyond ~1e10: the
        // nodes in the support are (nearly) on a hyperplane.
        for (unsigned int j = 0; j < n; ++j)
          {
            double d = M[j][j];
            for (unsigned int k = 0; k < j; ++k)
              d -= L[j][k] * L[j][k];
            if (!(d > 1e-10))
              return false;
            L[j][j] = std::sqrt(d);
            for (unsigned int i = j + 1; i < n; ++i)
              {
                double v = M[i][j];
                for (unsigned int k = 0; k < j; ++k)
                  v -= L[i][k] * L[j][k];
                L[i][j] = v / L[j][j];
              }
          }
        // Solve for the scaled right-hand side D e_1, then one step of
        // iterative refinement, so that M c = e_1 holds to round-off: the
        // reproduction sum phi = 1, sum phi x = x is exactly this residual.
        auto solve = [&](const std::array<double, n> &b) {
          std::array<double, n> y, x;
          for (unsigned int i = 0; i < n; ++i)
            {
              double v = b[i];
              for (unsigned int k = 0; k < i; ++k)
                v -= L[i][k] * y[k];
              y[i] = v / L[i][i];
            }
          for (int i = n - 1; i >= 0; --i)
            {
              double v = y[i];
              for (unsigned int k = i + 1; k < n; ++k)
                v -= L[k][i] * x[k];
              x[i] = v / L[i][i];
            }
          return x;
        };
        std::array<double, n> b{};
        b[0]                    = s[0];
        std::array<double, n> x = solve(b);
        std::array<double, n> r;
        for (unsigned int i = 0; i < n; ++i)
          {
            r[i] = b[i];
            for (unsigned int j = 0; j < n; ++j)
              r[i] -= M[i][j] * x[j];
          }
        const std::array<double, n> dx = solve(r);
        for (unsigned int i = 0; i < n; ++i)
          c[i] = s[i] * (x[i] + dx[i]);
        return true;
      }
    } // namespace



    double
    cubic_bspline(const double z)
    {
      const double r = std::abs(z);
      if (r < 1.)
        return 2. / 3. - r * r + 0.5 * r * r * r;
      if (r < 2.)
        return (2. - r) * (2. - r) * (2. - r) / 6.;
      return 0.;
    }



    template <int dim>
    RKPMKernel<dim>::RKPMKernel(const TransferParameters &parameters)
        : dilation_factor(parameters.dilation_factor)
    {
      if (!(dilation_factor > 0.))
        throw InputError("Coupling/Dilation factor: must be positive, got "
                         + std::to_string(dilation_factor));
    }



    template <int dim>
    std::string
    RKPMKernel<dim>::name() const
    {
      return "rkpm";
    }



    template <int dim>
    double
    RKPMKernel<dim>::dilation() const
    {
      return dilation_factor;
    }



    template <int dim>
    double
    RKPMKernel<dim>::window(const double z) const
    {
      return cubic_bspline(z);
    }



    template <int dim>
    void
    RKPMKernel<dim>::correct(const KernelData<dim> &data,
                             WeightRows<double>    &weights) const
    {
      const std::vector<Point<dim>> &points   = data.points;
      const std::vector<Point<dim>> &position = data.nodes.position;
      const unsigned int             n_points = points.size();
      constexpr unsigned int         n        = dim + 1;

      // M(x_I) = sum_J p(y) p(y)^T Phi_a(y) dV_J, y = x_J - x_I, over the
      // rows' nodes, then over all ranks: the weights are then the same
      // whatever the partition.
      std::vector<double> moments(n_points * n * n, 0.);
      for (unsigned int i = 0; i < n_points; ++i)
        for (unsigned int k = weights.start[i]; k < weights.start[i + 1]; ++k)
          {
            const Tensor<1, dim> y = position[weights.node[k]] - points[i];
            double              *M = &moments[i * n * n];
            double               p[n];
            p[0] = 1.;
            for (unsigned int d = 0; d < dim; ++d)
              p[d + 1] = y[d];
            for (unsigned int a = 0; a < n; ++a)
              for (unsigned int b = 0; b < n; ++b)
                M[a * n + b] += p[a] * p[b] * weights.value[k];
          }
      if (Utilities::MPI::n_mpi_processes(data.communicator) > 1)
        MPI_Allreduce(MPI_IN_PLACE,
                      moments.data(),
                      moments.size(),
                      MPI_DOUBLE,
                      MPI_SUM,
                      data.communicator);

      // phi_J = [M^-1 e_1] . p(y) Phi_a(y) dV_J
      unsigned int first_singular = n_points;
      for (unsigned int i = 0; i < n_points; ++i)
        {
          std::array<double, n> c;
          if (!solve_moment_system<n>(&moments[i * n * n], c))
            {
              first_singular = std::min(first_singular, i);
              continue;
            }
          for (unsigned int k = weights.start[i]; k < weights.start[i + 1]; ++k)
            {
              const Tensor<1, dim> y  = position[weights.node[k]] - points[i];
              double               cp = c[0];
              for (unsigned int d = 0; d < dim; ++d)
                cp += c[d + 1] * y[d];
              weights.value[k] *= cp;
            }
        }
      first_singular = Utilities::MPI::min(first_singular, data.communicator);
      if (first_singular < n_points)
        {
          std::ostringstream s;
          s << "Coupling: the moment matrix of "
            << internal::describe_point(first_singular, points[first_singular])
            << " is singular: too few fluid nodes in the support of its "
               "window; raise 'Coupling/Dilation factor' (now "
            << dilation_factor << ")";
          throw InputError(s.str());
        }
    }



    template class RKPMKernel<2>;
    template class RKPMKernel<3>;

    IFEM_REGISTER_COUPLING_KERNEL("rkpm",
                                  "reproducing kernel, cubic B-spline window, "
                                  "linear correction",
                                  RKPMKernel)
  } // namespace coupling
} // namespace ifem
