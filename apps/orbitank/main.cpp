// orbitank command-line tool (placeholder until the scenario runner lands).
#include <cstdio>

int main() {
  std::puts("orbitank: under construction");
  return 0;
}
