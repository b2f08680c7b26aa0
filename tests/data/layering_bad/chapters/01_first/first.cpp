// A chapter-01 file that reaches forward into chapter 02.
#include "later.hpp"
