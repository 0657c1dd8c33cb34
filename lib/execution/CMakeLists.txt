# lib/execution: the executor, camera pointing, the lock-step episode, deliberation, failsafe.
aloft_add_part(execution)
