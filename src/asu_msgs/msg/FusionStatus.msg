std_msgs/Header header
uint64 frames_integrated
uint64 frames_dropped           # bad encoding, size mismatch, missing transform, ...
uint64 pixels_skipped_last      # NaN, infinite, zero or negative depths in the last frame
uint32 num_blocks
uint32 max_blocks
uint32 changed_blocks_last
float64 integrate_ms_last
string last_error
