// quat-verify: see quat-verify.1 and verify/cli.h.
#include "verify/cli.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    std::ios::sync_with_stdio(true);
    return lqverify::main_cli(args, std::cout, std::cerr);
}
