# Status of asu_semantic_node, published after every semantic map update (semantic/status).
std_msgs/Header header
uint64 update_count             # semantic map updates so far
uint64 tsdf_messages            # asu_msgs/TsdfBlocks messages received
uint64 rejected_messages        # wrong geometry (voxel size, block size, truncation)
uint64 rejected_blocks          # wrong array sizes or non-finite values (the rest of the message is used)
uint64 nan_blocks_skipped       # dirty blocks the map skipped for non-finite values (kept as they were)
uint32 blocks_total             # blocks with labels in the map
uint32 blocks_recomputed        # last update: blocks run through the network
uint32 blocks_reused            # last update: labelled blocks kept as they were
uint32 blocks_removed           # last update: blocks whose labels are gone
uint32 blocks_pending           # dirty blocks left for the next update (~max_blocks_per_update)
uint32 changes_gated            # last update: block changes below ~relabel_min_input_change (labels kept)
uint64 changes_gated_total      # the same, summed over all updates
uint64 surface_voxels           # labelled surface voxels in the map
uint32[] voxels_per_class       # num_classes entries: surface voxels by argmax label
float64 total_entropy_nats      # sum over surface voxels of the class entropy
float64 latency_ms              # last update: wall time from the oldest unprocessed TSDF message to publication
float64 encode_ms               # last update: input encoding
float64 network_ms              # last update: forward calls of the network
float64 total_ms                # last update: the whole update, messages included
uint32 fused_frames             # fusion integration_count covered by the last update
float64 ms_per_fused_frame      # total_ms / fused_frames (0 when no frame was covered)
uint32 num_objects              # object instances at the last object update
string model_path               # the ONNX model in use
