// flagged: chapter 02 names chapter 05
#include "05_late/late.h"
