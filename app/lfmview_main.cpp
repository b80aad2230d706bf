#include <cstdio>
int main() { std::puts("lfmview: being written"); return 1; }
