// repair_memory PATH: repairs a q_learner memory that fails its checks, on a stopped q_learner
// (memory_repair.h); prints what was kept and dropped. Exit 0: repaired or intact; 1: nothing
// could be recovered (the file is left as it was); 2: usage.
#include <iostream>

#include "bala/q_learner/memory_repair.h"

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::cerr << "usage: rosrun bala repair_memory PATH   (q_learner's ~database_path; stop q_learner first)\n";
    return 2;
  }
  bala::RepairReport report;
  std::string error;
  if (!bala::repairMemory(argv[1], &report, &error)) {
    std::cerr << "repair_memory: " << argv[1] << " not repaired: " << error << "\n";
    return 1;
  }
  if (report.intact) std::cout << "repair_memory: " << argv[1] << " passes every check; nothing was changed\n";
  else std::cout << "repair_memory: " << argv[1] << " repaired (the original is kept as " << report.moved_to
                 << "): " << report.summary() << "\n";
  return 0;
}
