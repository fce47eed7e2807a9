#include <cstdio>
int main() { std::puts("fiberdem"); return 0; }
