model: arm
