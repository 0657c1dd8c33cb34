# aloft-microbench (Google Benchmark).
