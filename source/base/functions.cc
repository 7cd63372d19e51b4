#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <deal.II/lac/vector.h>

#include <map>
#include <sstream>

namespace ifem
{
  template <int dim>
  std::unique_ptr<Function<dim>>
  make_function(const std::string &expressions,
                const unsigned int n_components,
                const std::string &parameter_name)
  {
    const std::vector<std::string> parts
      = Utilities::split_string_list(expressions, ';');
    if (parts.size() != n_components)
      throw InputError(parameter_name + " = '" + expressions + "': expected "
                       + std::to_string(n_components)
                       + " ';'-separated expressions, found "
                       + std::to_string(parts.size()));
    auto              f = std::make_unique<FunctionParser<dim>>(n_components);
    const std::string vars = dim == 2 ? "x,y,t" : "x,y,z,t";
    std::map<std::string, double> constants{{"pi", numbers::PI}};
    try
      {
        f->initialize(vars, parts, constants, true);
        // muparser reports some errors only at the first evaluation.
        Vector<double> v(n_components);
        f->vector_value(Point<dim>(), v);
      }
    catch (const std::exception &e)
      {
        std::string msg = e.what();
        if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
          {
            std::ostringstream os;
            d->print_info(os);
            msg = os.str();
          }
        throw InputError(parameter_name + " = '" + expressions
                         + "' is not a valid function of " + vars + ": " + msg);
      }
    return f;
  }

  template std::unique_ptr<Function<2>>
  make_function<2>(const std::string &,
                   const unsigned int,
                   const std::string &);
  template std::unique_ptr<Function<3>>
  make_function<3>(const std::string &,
                   const unsigned int,
                   const std::string &);
} // namespace ifem
