# Board-independent firmware apps and the HAL interfaces they call. Depends on common/ only.
