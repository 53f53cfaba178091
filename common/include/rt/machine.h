#pragma once
// machine.h: the machine a measurement ran on, read from the machine itself.
//
// Every program that prints a time also prints where it was measured, so that a number in
// a page can be traced to its machine, and a student's numbers are labelled as theirs.
#include <string>

namespace rt {

// "2 hardware threads, Intel(R) Xeon(R) CPU @ 2.20GHz, Linux 6.1.0-18-amd64": the number of
// hardware threads, the processor's model name (from /proc/cpuinfo where there is one) and
// the operating system (uname). Parts that cannot be read are left out.
std::string machine_description();

}  // namespace rt
