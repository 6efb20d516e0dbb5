# Dataset loaders, the synthetic scene generator and the fixed start/goal problems come here.
