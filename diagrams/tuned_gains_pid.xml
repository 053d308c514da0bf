<?xml version="1.0" encoding="UTF-8"?>
<parameters diagram="closed_loop_pid" doc="tuned by blocksim tune">
    <param name="Kp" value="63.23722668256366" unit="V/m" doc="tuned in [10, 400] from 126.82"/>
    <param name="Ki" value="0" unit="V/(m s)" doc="tuned in [0, 400] from 99.24"/>
    <param name="Kd" value="17.073073864208325" unit="V s/m" doc="tuned in [0, 40] from 16.98"/>
    <tuning objective="1*itae of closed_loop_pid(ML=2.5) + 1*itae of closed_loop_pid(ML=5) + 1*itae of closed_loop_pid(ML=8) + 10*rmse of tracking_pid(ML=2.5, f=0.5) + 10*rmse of tracking_pid(ML=5, f=0.5) + 10*rmse of tracking_pid(ML=8, f=0.5)" value="0.49883425271818616" start_value="1.9503701490218452" evaluations="146" infeasible="0" algorithm="sbplx" stop="local: step below xtol"/>
</parameters>
