package org.robolanes.lanes.ide;

/**
 * Use this class to register ide components.
 */
public class LanesIdeModule extends AbstractLanesIdeModule {
}
