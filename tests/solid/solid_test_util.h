// Builds a Solid from .prm text, for the solid tests.
#ifndef ifem_tests_solid_util_h
#define ifem_tests_solid_util_h

#include <ifem/base/parameters.h>
#include <ifem/solid/solid.h>

#include <memory>
#include <string>

template <int dim>
std::unique_ptr<ifem::solid::Solid<dim>>
make_solid(dealii::ParameterHandler &prm, const std::string &text)
{
  prm.declare_entry("Problem type", "solid", dealii::Patterns::Anything());
  prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3));
  ifem::solid::Solid<dim>::declare_parameters(prm);
  ifem::parse_parameters(prm, text, "test", {});
  return std::make_unique<ifem::solid::Solid<dim>>(prm);
}

#endif
