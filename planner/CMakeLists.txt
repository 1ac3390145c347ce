# PA-BT planner (issue 3)
