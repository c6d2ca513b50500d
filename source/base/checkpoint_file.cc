#include <deal.II/base/exceptions.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <utility>
#include <vector>

namespace kessel::base
{
  namespace
  {
    const std::string head_mark = "kessel-checkpoint-1\n", end_mark = "\nend\n";

    /// (step, path) of the checkpoints in @p directory, oldest first.
    std::vector<std::pair<unsigned long, std::string>>
    checkpoints(const std::string &directory)
    {
      std::vector<std::pair<unsigned long, std::string>> found;
      if (!std::filesystem::is_directory(directory))
        return found;
      const std::regex name("checkpoint-([0-9]+)\\.bin");
      std::smatch      match;
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
          const std::string file = entry.path().filename().string();
          if (std::regex_match(file, match, name))
            found.emplace_back(std::stoul(match[1]), entry.path().string());
        }
      std::sort(found.begin(), found.end());
      return found;
    }
  } // namespace



  std::string
  write_checkpoint_file(const std::string  &directory,
                        const unsigned long step,
                        const std::string  &data,
                        const unsigned int  keep)
  {
    const std::string filename =
      directory + "/checkpoint-" + std::to_string(step) + ".bin";
    {
      AtomicFile file(filename);
      file.stream() << head_mark << data.size() << '\n' << data << end_mark;
      file.commit();
    }
    auto existing = checkpoints(directory);
    while (existing.size() > std::max(1u, keep))
      {
        std::filesystem::remove(existing.front().second);
        existing.erase(existing.begin());
      }
    return filename;
  }



  unsigned int
  remove_checkpoint_files(const std::string &directory)
  {
    const auto found = checkpoints(directory);
    for (const auto &[step, path] : found)
      std::filesystem::remove(path);
    return found.size();
  }



  std::string
  read_latest_checkpoint_file(
    const std::string                              &directory,
    const std::function<void(const std::string &)> &load,
    std::ostream                                   &log)
  {
    const auto found = checkpoints(directory);
    AssertThrow(
      !found.empty(),
      dealii::ExcMessage(
        "Resume: no checkpoint-<step>.bin in '" + directory +
        "' (runs write them there: 3D runs every Checkpoint/Wall time "
        "between checkpoints (30 min by default) and Steps between "
        "checkpoints, at the end of every cycle of a run until periodic "
        "and when a step fails for good; 0D and 1D runs until periodic at "
        "the end of every cycle)."));
    for (auto it = found.rbegin(); it != found.rend(); ++it)
      {
        try
          {
            std::ifstream in(it->second, std::ios::binary);
            std::string   text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
            AssertThrow(text.compare(0, head_mark.size(), head_mark) == 0,
                        dealii::ExcMessage("not a Kessel checkpoint"));
            std::size_t       used = 0;
            const std::size_t size =
              std::stoul(text.substr(head_mark.size()), &used);
            const std::size_t start = head_mark.size() + used + 1;
            AssertThrow(start + size + end_mark.size() == text.size() &&
                          text.compare(start + size,
                                       end_mark.size(),
                                       end_mark) == 0,
                        dealii::ExcMessage("the file is incomplete"));
            load(text.substr(start, size));
            return it->second;
          }
        catch (const std::exception &)
          {
            log << "Resume: " << it->second
                << " cannot be read, trying an older checkpoint\n";
          }
      }
    AssertThrow(false,
                dealii::ExcMessage("Resume: no checkpoint in '" + directory +
                                   "' can be read."));
    return {};
  }
} // namespace kessel::base
