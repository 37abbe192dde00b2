// The tfd subcommands. Each takes its arguments after the command name and returns the exit
// status: 0 on success, 1 when the work failed (the reason is printed), 2 on a usage error.
#ifndef tfd_Commands_h
#define tfd_Commands_h

#include <string>
#include <vector>

namespace tfdcli
{
int Curvature(const std::vector<std::string>& args);
int Demo(const std::vector<std::string>& args);
int Edit(const std::vector<std::string>& args);
int EdgeField(const std::vector<std::string>& args);
int Field(const std::vector<std::string>& args);
int Hatch(const std::vector<std::string>& args);
int Paint(const std::vector<std::string>& args);
int Remesh(const std::vector<std::string>& args);
int Render(const std::vector<std::string>& args);
int Strokes(const std::vector<std::string>& args);
int Topology(const std::vector<std::string>& args);
}

#endif
