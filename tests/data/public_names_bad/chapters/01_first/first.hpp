// A fixture for tests/tools/public_names.py: one name used by its chapter, one for a later chapter.
#pragma once

namespace fixture {

int usedHere();
int forALaterChapter();

} // namespace fixture
