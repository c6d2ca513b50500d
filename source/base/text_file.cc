#include <deal.II/base/exceptions.h>

#include <kessel/base/text_file.h>

#include <fstream>
#include <sstream>

namespace kessel::base
{
  std::string
  read_text_file(const std::string &filename, const std::string &what)
  {
    std::ifstream in(filename);
    AssertThrow(in,
                dealii::ExcMessage("Cannot open the " + what + " '" + filename +
                                   "'."));
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }



  nlohmann::json
  parse_json(const std::string &text, const std::string &source)
  {
    try
      {
        return nlohmann::json::parse(text);
      }
    catch (const nlohmann::json::parse_error &e)
      {
        AssertThrow(false,
                    dealii::ExcMessage(source +
                                       " is not valid JSON: " + e.what()));
      }
    catch (const nlohmann::json::exception &e) // e.g. a number overflow
      {
        AssertThrow(false,
                    dealii::ExcMessage(source +
                                       " cannot be read as JSON: " + e.what()));
      }
    return {};
  }
} // namespace kessel::base
