#include "first.hpp"

int fixture::usedHere() {
    return 1;
}

int fixture::forALaterChapter() {
    return 2;
}

int main() {
    return fixture::usedHere() - 1;
}
