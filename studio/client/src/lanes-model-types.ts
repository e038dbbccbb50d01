/** The lane diagram's element types: keep in step with LanesModelTypes.java on the server. */
export const LanesModelTypes = {
    VARIABLES: 'node:variables',
    VARIABLES_TITLE: 'label:variables-title',
    VARIABLE: 'label:variable',
    LANE: 'node:lane',
    LANE_OFFERS: 'label:offers',
    ACTION: 'node:action',
    ACTION_NAME: 'label:action-name',
    ACTION_CALL: 'label:action-call',
    ACTION_DURATION: 'label:action-duration',
    TIMING: 'label:timing',
    DEPENDENCY: 'edge:dependency'
} as const;

/** The palette's creation type for one action definition: node:action:Base.MoveTo */
export function actionTypePrefix(resource: string): string {
    return `${LanesModelTypes.ACTION}:${resource}.`;
}
