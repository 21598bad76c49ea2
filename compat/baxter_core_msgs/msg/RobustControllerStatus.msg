# Status of a robust controller (e.g. calibration or tare routine).
bool isEnabled

int32 complete
int32 NOT_COMPLETE = 0
int32 COMPLETE_W_FAILURE = 1
int32 COMPLETE_W_SUCCESS = 2

# uid of the enable message being followed.
string controlUid
bool timedOut
string[] errorCodes
string[] labels
