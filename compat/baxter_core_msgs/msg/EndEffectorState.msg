# State of end effector id. The uint8 flags are STATE_FALSE / STATE_TRUE / STATE_UNKNOWN;
# position and force are percentages (0 = closed / none, 100 = open / max); state is JSON.
time timestamp
uint32 id

uint8 STATE_FALSE = 0
uint8 STATE_TRUE = 1
uint8 STATE_UNKNOWN = 2

uint8 enabled
uint8 calibrated
uint8 ready
uint8 moving
uint8 gripping
uint8 missed
uint8 error
uint8 reverse

float32 position
float32 POSITION_CLOSED = 0.0
float32 POSITION_OPEN = 100.0

float32 force
float32 FORCE_MIN = 0.0
float32 FORCE_MAX = 100.0

string state

# The last command handled.
string command
string command_sender
uint32 command_sequence
