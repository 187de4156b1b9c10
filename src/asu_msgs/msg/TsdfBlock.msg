# One TSDF block: block_size^3 voxels, x fastest, then y, then z (index = x + s*(y + s*z)).
int32[3] index              # block index on the shared grid (block i covers voxels [i*s, (i+1)*s))
float32[] tsdf_m            # signed distance (m), truncated; only meaningful where weight > 0
float32[] weight            # integration weight (0 = unobserved)
uint8[] rgb                 # 3 bytes per voxel
