#!/usr/bin/env bash
# build-devK$1: build-cuda's solve with cuda_interaction.cu compiled for SPH_WALK_TILES=$1 (warp-walk branch).
set -e
cd /work/main/build-cuda
N=$1; D=/work/main/build-devK$N
rm -rf $D; mkdir -p $D/bin $D/obj
/usr/local/cuda/bin/nvcc -forward-unknown-to-host-compiler -I/work/main -isystem=/usr/local/cuda/include -O3 -DNDEBUG --generate-code=arch=compute_90,code=[compute_90,sm_90] --expt-relaxed-constexpr -lineinfo -std=c++17 -prec-div=false -prec-sqrt=false -ftz=true -DSPH_WALK_TILES=$N -x cu -c /work/main/solver/cuda/cuda_interaction.cu -o $D/obj/cuda_interaction.cu.o
O=solver/cuda/CMakeFiles/sph_solver_cuda.dir
ar qc $D/obj/libcuda.a $O/cuda_backend.cu.o $O/cuda_integrate.cu.o $D/obj/cuda_interaction.cu.o $O/cuda_mdbc.cu.o $O/cuda_neighbours.cu.o $O/cuda_shifting.cu.o
/usr/bin/c++ -O3 -DNDEBUG solver/CMakeFiles/solve.dir/main.cpp.o -o $D/bin/solve -L/usr/local/cuda/targets/x86_64-linux/lib solver/libsph_solver.a /usr/lib/gcc/x86_64-linux-gnu/12/libgomp.so /usr/lib/x86_64-linux-gnu/libpthread.a $D/obj/libcuda.a common/libsph_common.a /usr/lib/x86_64-linux-gnu/libpugixml.a /usr/local/cuda/lib/libcudart_static.a -ldl /usr/lib/x86_64-linux-gnu/librt.a -lcudadevrt -lcudart_static -lrt -lpthread -ldl
cp bin/make_dambreak_case $D/bin/
strip $D/bin/*; rm -rf $D/obj
echo done $N
