// The random stress of fluctuating hydrodynamics: its entries and its
// per-quadrature-point, per-step samples.
#include <ifem/base/exceptions.h>
#include <ifem/fluid/brownian_stress.h>

#include <cmath>
#include <string>

namespace ifem
{
  namespace fluid
  {
    void
    BrownianParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Brownian motion");
      prm.declare_entry("Temperature",
                        "0",
                        Patterns::Double(),
                        "Temperature T of the random stress (fluctuating "
                        "hydrodynamics, doc/brownian.md); 0: none.");
      prm.declare_entry("Boltzmann constant",
                        "1.380649e-23",
                        Patterns::Double(),
                        "k_B in the scene's energy unit per unit of "
                        "Temperature (1.380649e-23 J/K in SI; 1.380649e-5 "
                        "pN um/K in um, s, pN; 1 when Temperature is "
                        "k_B T).");
      prm.declare_entry("Seed",
                        "",
                        Patterns::Anything(),
                        "A non-negative integer: the stress depends on it, "
                        "the time step number and the cell only. Required "
                        "when Temperature > 0.");
      prm.leave_subsection();
    }

    void
    BrownianParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Brownian motion");
      temperature              = prm.get_double("Temperature");
      boltzmann_constant       = prm.get_double("Boltzmann constant");
      const std::string s_seed = prm.get("Seed");
      prm.leave_subsection();
      if (!(temperature >= 0.))
        throw InputError("Brownian motion/Temperature = "
                         + std::to_string(temperature)
                         + " must not be negative");
      if (!(boltzmann_constant > 0.))
        throw InputError("Brownian motion/Boltzmann constant must be "
                         "positive");
      seed = 0;
      if (!s_seed.empty())
        {
          std::size_t end = 0;
          try
            {
              if (s_seed.find('-') == std::string::npos)
                seed = std::stoull(s_seed, &end);
            }
          catch (...)
            {
              end = 0;
            }
          if (end == 0 || s_seed.find_first_not_of(" \t", end) != s_seed.npos)
            throw InputError("Brownian motion/Seed = '" + s_seed
                             + "' is not a non-negative integer");
        }
      else if (active())
        throw InputError("Brownian motion/Seed: Temperature > 0 needs a "
                         "seed (the random stress is reproducible)");
    }

    template <int dim>
    SymmetricTensor<2, dim>
    standard_random_stress(std::mt19937_64 &generator)
    {
      std::normal_distribution<double> normal(0., 1.);
      Tensor<2, dim>                   w;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          w[i][j] = normal(generator);
      // (W + W^T)/sqrt(2) has <A_ij A_kl> = d_ik d_jl + d_il d_jk
      const SymmetricTensor<2, dim> a = symmetrize(w) * std::sqrt(2.);
      return deviator(a);
    }

    template <int dim>
    void
    brownian_stresses(const BrownianParameters             &parameters,
                      const double                          viscosity,
                      const std::vector<double>            &volumes,
                      const double                          dt,
                      const unsigned int                    step,
                      const CellId                         &cell,
                      std::vector<SymmetricTensor<2, dim>> &stresses)
    {
      const CellId::binary_type id = cell.to_binary<dim>();
      std::seed_seq   sequence{static_cast<std::uint32_t>(parameters.seed),
                             static_cast<std::uint32_t>(parameters.seed >> 32),
                             static_cast<std::uint32_t>(step),
                             static_cast<std::uint32_t>(id[0]),
                             static_cast<std::uint32_t>(id[1]),
                             static_cast<std::uint32_t>(id[2]),
                             static_cast<std::uint32_t>(id[3])};
      std::mt19937_64 generator(sequence);
      const double    kt_mu = 2. * parameters.boltzmann_constant
                           * parameters.temperature * viscosity / dt;
      stresses.resize(volumes.size());
      for (unsigned int q = 0; q < volumes.size(); ++q)
        stresses[q] = std::sqrt(kt_mu / volumes[q])
                      * standard_random_stress<dim>(generator);
    }

#define IFEM_INSTANTIATE(dim)                                   \
  template SymmetricTensor<2, dim> standard_random_stress<dim>( \
    std::mt19937_64 &);                                         \
  template void brownian_stresses<dim>(                         \
    const BrownianParameters &,                                 \
    double,                                                     \
    const std::vector<double> &,                                \
    double,                                                     \
    unsigned int,                                               \
    const CellId &,                                             \
    std::vector<SymmetricTensor<2, dim>> &);

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
