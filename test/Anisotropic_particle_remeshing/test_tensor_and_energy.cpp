// placeholder: tests of this theme are added by their owner
#include <gtest/gtest.h>
