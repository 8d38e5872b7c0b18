// Reading a CalculiX 2.20 run for the deck comparison tests: runs `ccx` on a deck written by calculix_deck()
// and reads its .dat file (the eigenvalue table of the *FREQUENCY step and the displacement tables that each
// static step's *NODE PRINT writes, in step order). Test helper; the format is that of the CalculiX 2.20
// User's Manual (Dhondt), section "*NODE PRINT" and the frequency step output.
#pragma once
#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rtb::test {

struct CalculixRun {
  bool ok = false;
  std::string log;                                          // what went wrong
  std::vector<double> frequencies_hz;                       // the eigenvalue table's CYCLES/TIME column
  std::vector<std::map<int, Eigen::Vector3d>> displacements;  // per static step: ccx node -> (ux, uy, uz) [m]
};

// Writes `deck` to DIR/NAME.inp, runs `ccx -i NAME` in DIR and reads DIR/NAME.dat.
inline CalculixRun run_calculix(const std::string& ccx, const std::filesystem::path& dir, const std::string& name,
                                const std::string& deck) {
  CalculixRun r;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".inp")) << deck;
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 '" + ccx + "' -i " + name + " > " + name + ".log 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    r.log = "ccx failed: see " + (dir / (name + ".log")).string();
    return r;
  }
  std::ifstream in(dir / (name + ".dat"));
  std::string line;
  enum { None, Eigen, Disp } state = None;
  while (std::getline(in, line)) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) {
      state = r.frequencies_hz.empty() ? Eigen : None;
      continue;
    }
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
      state = Disp;
      r.displacements.emplace_back();
      continue;
    }
    std::istringstream ls(line);
    if (state == Eigen) {
      int mode;
      double lambda, omega, f, imag;
      if (ls >> mode >> lambda >> omega >> f >> imag) r.frequencies_hz.push_back(f);
      else if (!r.frequencies_hz.empty() && line.find_first_not_of(' ') == std::string::npos) state = None;
    } else if (state == Disp) {
      int node;
      Eigen::Vector3d u;
      if (ls >> node >> u.x() >> u.y() >> u.z()) r.displacements.back()[node] = u;
    }
  }
  r.ok = !r.frequencies_hz.empty();
  if (!r.ok) r.log = "no eigenvalue table in " + (dir / (name + ".dat")).string();
  return r;
}

}  // namespace rtb::test
