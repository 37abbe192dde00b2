// The replay: a fuzz target's LLVMFuzzerTestOneInput run once on each file named on the command
// line (a folder: each file in it), without libFuzzer, so every build (gcc too, and the ASan
// build) replays the seeds and the kept crash inputs as a test. A finding aborts the program.
#include "FuzzTarget.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  if (argc < 2)
  {
    std::cerr << "usage: " << argv[0] << " FILE|FOLDER...\n";
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int k = 1; k < argc; ++k)
  {
    const fs::path given(argv[k]);
    std::error_code error;
    if (fs::is_directory(given, error))
    {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(given))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
      // A fixed order, so a failure reproduces the same way on every machine.
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    }
    else if (fs::is_regular_file(given, error))
    {
      inputs.push_back(given);
    }
    else
    {
      // A seed that went missing would otherwise make the test pass on nothing.
      std::cerr << "no such input: " << given.string() << "\n";
      return 1;
    }
  }
  for (const fs::path& path : inputs)
  {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes{ std::istreambuf_iterator<char>(in),
      std::istreambuf_iterator<char>() };
    if (!in.good() && !in.eof())
    {
      std::cerr << "cannot read " << path.string() << "\n";
      return 1;
    }
    // Named before it runs: if it crashes, the last line says which input did it.
    std::cout << "replay " << path.string() << std::endl;
    // libFuzzer never passes a null pointer, not even for an empty input.
    static const char none = 0;
    LLVMFuzzerTestOneInput(
      reinterpret_cast<const std::uint8_t*>(bytes.empty() ? &none : bytes.data()), bytes.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return inputs.empty() ? 1 : 0;
}
