# Counters of the frame_capture nodelet, published at 1 Hz on ~stats.
# All counts are totals since the nodelet started.
std_msgs/Header header
uint64 received          # camera images received
uint64 published         # normalised frames published on the output topic
uint64 skipped           # valid images dropped by the cadence (one frame per period is kept)
uint64 rejected          # images rejected as bad input (sum of reject_counts)
string[] reject_reasons  # reason names: zero_size, step_mismatch, unsupported_encoding, stamp_backwards, stamp_future
uint64[] reject_counts   # rejections per reason, parallel to reject_reasons
float64 period           # current cadence period, seconds
uint32 width             # current output width, pixels
uint32 height            # current output height, pixels
float64 mean_process_us  # mean conversion + resize time of published frames in the last second, microseconds
bool subscribed          # whether the camera is subscribed now (lazy: only while the output has subscribers)
