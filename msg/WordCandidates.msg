# The top-k vocabulary words nearest to one feature vector (the paper's Eq. 1 candidates).
std_msgs/Header header   # stamp of the frame they come from
uint8 NOUN=0
uint8 VERB=1
uint8 kind               # NOUN (from the CNN vector) or VERB (from the LSTM vector)
uint32[] ids             # vocabulary ids, best first
string[] words           # the lemmas, parallel to ids
float32[] confidences    # in [0, 1], parallel to ids
