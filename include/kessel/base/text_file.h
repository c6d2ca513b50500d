#ifndef KESSEL_BASE_TEXT_FILE_H
#define KESSEL_BASE_TEXT_FILE_H

#include <nlohmann/json.hpp>

#include <string>

namespace kessel::base
{
  /// The whole file; throws "Cannot open the <what> '<filename>'." if it
  /// cannot be read.
  std::string
  read_text_file(const std::string &filename, const std::string &what);

  /// Parses JSON; a syntax error throws with @p source and the position.
  nlohmann::json
  parse_json(const std::string &text, const std::string &source);

  /// Whether @p s ends with @p suffix (file extensions).
  inline bool
  ends_with(const std::string &s, const std::string &suffix)
  {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
} // namespace kessel::base

#endif
