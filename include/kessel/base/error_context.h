#ifndef KESSEL_BASE_ERROR_CONTEXT_H
#define KESSEL_BASE_ERROR_CONTEXT_H

#include <deal.II/base/exceptions.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace kessel::base
{
  /// The message of @p e without deal.II's banner and stack trace.
  inline std::string
  error_message(const std::exception &e)
  {
    std::string text = e.what();
    if (const auto *d = dynamic_cast<const dealii::ExceptionBase *>(&e))
      {
        std::ostringstream message;
        d->print_info(message);
        text = message.str();
      }
    text.erase(0, text.find_first_not_of(" \n"));
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    return text;
  }

  /**
   * Runs @p work; an error escaping it is rethrown with @p filename in
   * front (unless the message names it already), so that every failure of
   * a run says which input it came from, however deep it was raised.
   */
  template <typename F>
  auto
  in_context_of(const std::string &filename, const F &work)
  {
    try
      {
        return work();
      }
    catch (const std::exception &e)
      {
        const std::string text = error_message(e);
        if (text.find(filename) != std::string::npos)
          throw std::runtime_error(text);
        throw std::runtime_error(filename + ": " + text);
      }
  }
} // namespace kessel::base

#endif
