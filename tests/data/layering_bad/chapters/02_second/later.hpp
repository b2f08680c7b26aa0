// A chapter-02 header.
#pragma once
