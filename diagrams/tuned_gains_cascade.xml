<?xml version="1.0" encoding="UTF-8"?>
<parameters diagram="closed_loop_cascade" doc="tuned by blocksim tune">
    <param name="Kp" value="146.23924972618096" unit="V/m" doc="tuned in [10, 400] from 126.82"/>
    <param name="Ki" value="8.893782923210978" unit="V/(m s)" doc="tuned in [0, 400] from 99.24"/>
    <param name="Kd" value="18.98" unit="V s/m" doc="tuned in [0, 40] from 16.98"/>
    <tuning objective="1*itae of closed_loop_cascade(ML=2.5) + 1*itae of closed_loop_cascade(ML=5) + 1*itae of closed_loop_cascade(ML=8) + 10*rmse of tracking_cascade(ML=2.5, f=0.5) + 10*rmse of tracking_cascade(ML=5, f=0.5) + 10*rmse of tracking_cascade(ML=8, f=0.5)" value="0.2509792021648879" start_value="0.496304232988518" evaluations="150" infeasible="0" algorithm="sbplx" stop="local: evaluation budget used"/>
</parameters>
