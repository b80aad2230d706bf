// lfmsynth: placeholder until the generator lands.
int main() { return 1; }
