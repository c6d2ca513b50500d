// Shared by the network tests that check error messages: runs a callable
// and prints the "Additional information" of the deal.II exception it
// throws, on one line (or "no error"), to @p out (MPI tests: rank 0's).

#ifndef KESSEL_TESTS_NETWORK_EXPECT_ERROR_H
#define KESSEL_TESTS_NETWORK_EXPECT_ERROR_H

#include <deal.II/base/exceptions.h>

#include <iostream>
#include <string>

template <typename F>
void
expect_error(const std::string &what, const F &f, std::ostream &out = std::cout)
{
  try
    {
      f();
      out << what << ": no error\n";
    }
  catch (const dealii::ExceptionBase &e)
    {
      const std::string message = e.what();
      const auto        start   = message.find("Additional information:");
      std::string       text    = message.substr(start + 24);
      text                      = text.substr(0, text.find("\n\nStacktrace"));
      for (char &c : text)
        if (c == '\n')
          c = ' ';
      while (text.find("  ") != std::string::npos)
        text.replace(text.find("  "), 2, " ");
      out << what << ": " << text.substr(text.find_first_not_of(' ')) << '\n';
    }
}

#endif
