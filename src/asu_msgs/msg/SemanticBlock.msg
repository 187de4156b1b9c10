# The class distribution of the surface voxels of one 8^3 TSDF block (asu_semantic).
# Per-voxel arrays are in the order of `voxels`; prob and prev_prob are voxels x num_classes,
# row-major (the num_classes values of voxel i start at i * num_classes).
int32[3] index          # block index on the shared grid (block i covers voxels [8i, 8i + 8))
uint16[] voxels         # linear indices x + 8 * (y + 8 * z) of the block's surface voxels, ascending
uint8[] labels          # argmax class id (asu_core class catalog) per voxel
float32[] confidence    # probability of the label per voxel, in [0, 1]
float32[] prob          # current distribution per voxel
float32[] prev_prob     # the distribution before the last recompute that changed it (where has_prev)
uint8[] has_prev        # 1 when prev_prob holds an earlier, different distribution of the voxel
