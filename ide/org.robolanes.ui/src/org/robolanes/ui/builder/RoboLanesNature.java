package org.robolanes.ui.builder;

import java.util.Arrays;

import org.eclipse.core.resources.ICommand;
import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.IProjectDescription;
import org.eclipse.core.resources.IProjectNature;
import org.eclipse.core.runtime.CoreException;

/** Marks a RoboLanes project: its files are validated by {@link RoboLanesBuilder}. */
public class RoboLanesNature implements IProjectNature {

	public static final String ID = "org.robolanes.ui.nature";

	private IProject project;

	@Override
	public void configure() throws CoreException {
		IProjectDescription description = project.getDescription();
		ICommand[] commands = description.getBuildSpec();
		if (Arrays.stream(commands).noneMatch(command -> RoboLanesBuilder.ID.equals(command.getBuilderName()))) {
			ICommand builder = description.newCommand();
			builder.setBuilderName(RoboLanesBuilder.ID);
			ICommand[] withBuilder = Arrays.copyOf(commands, commands.length + 1);
			withBuilder[commands.length] = builder;
			description.setBuildSpec(withBuilder);
			project.setDescription(description, null);
		}
	}

	@Override
	public void deconfigure() throws CoreException {
		IProjectDescription description = project.getDescription();
		description.setBuildSpec(Arrays.stream(description.getBuildSpec())
				.filter(command -> !RoboLanesBuilder.ID.equals(command.getBuilderName())).toArray(ICommand[]::new));
		project.setDescription(description, null);
	}

	@Override
	public IProject getProject() {
		return project;
	}

	@Override
	public void setProject(IProject project) {
		this.project = project;
	}
}
