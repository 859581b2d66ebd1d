// //tools:fmt_star — see tools/plan_main.h for the flags and exit codes.
#include "tools/plan_main.h"

int main(int argc, char** argv) { return kinoplan::PlanMain(argc, argv, "fmt"); }
