# One folder per board or target; each implements the HAL.
