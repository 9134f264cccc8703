// The `hamilton` program: one subcommand per file (app/cmd_*.cpp), each a thin shell over a library
// function. Exit status: 0 done, 2 bad input or usage, 1 internal failure.
#include <iostream>

int main(int argc, char** argv) {
  std::cerr << "hamilton: no subcommands yet\n";
  return 2;
}
