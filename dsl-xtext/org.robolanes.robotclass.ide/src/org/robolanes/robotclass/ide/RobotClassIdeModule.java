package org.robolanes.robotclass.ide;

/**
 * Use this class to register ide components.
 */
public class RobotClassIdeModule extends AbstractRobotClassIdeModule {
}
