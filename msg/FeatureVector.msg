# A feature vector computed from one camera frame: the CNN's 4096-d "noun vector"
# or the LSTM's 80-d "verb vector".
std_msgs/Header header   # stamp and frame_id of the camera frame it was computed from
string model             # model identifier (manifest name + sha256 prefix of the weights)
float32[] data           # the vector; its length is the model's output dimension
