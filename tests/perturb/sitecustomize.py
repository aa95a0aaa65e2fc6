"""Child interpreters of a perturbed test run (`sdp_noise.py`): the SDP's answers moved here too."""

import sdp_noise

sdp_noise.install_from_environment()
