// flagged: tests/support names a chapter
#include "02_early/early.h"
