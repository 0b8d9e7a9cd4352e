plant: {k_y: 1e7}
observer: {L1: 1e6}
